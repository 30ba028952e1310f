// Domain decomposition (docs/distributed.md): what a backend that advances one rank's part of the
// domain asks of the other ranks. The backend sees only this interface; the MPI implementation
// is solver/distributed/mpi_rank_exchange.hpp.
//
// Each rank owns the particles inside its part of the domain and holds, besides, a halo: copies of
// the other ranks' particles within RankExchange::halo_width of its part, exchanged once per step
// before the sort. The halo is two interaction radii wide, so one exchange serves both passes of
// a symplectic step: the first pass is exact for every halo particle within one radius of the
// part, the predictor moves them, and the second pass of every owned particle then sees exact
// neighbours. Only owned particles enter the checks, the time-step bounds and the body loads;
// those are combined over the ranks here, with the same bits on every rank, so every rank takes
// the same time step and moves the bodies alike.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/backend/backend.hpp"
#include "solver/physics/dem/hertz_contact.hpp"

namespace scree {

// The contact springs of the body particles (kContactCapacity records per member, member index =
// particle id - first_member_id): they travel with a body particle that changes rank.
struct MemberSprings {
  ContactRecord* records = nullptr;
  std::uint32_t first_member_id = 0;
  std::uint32_t member_count = 0;
};

// The particles of a rank that the next exchange leaves alone: those whose coordinate c on `axis`
// has lower <= c < upper are inside the rank's part and in no other rank's halo. A backend that
// keeps its particles elsewhere (the CUDA backend) hands exchange() only the others, unless
// `everything` is set: that exchange may move the part boundaries and must see every particle.
struct ExchangeInterior {
  int axis = 0;
  double lower = 0.0;
  double upper = 0.0;
  bool everything = true;
};

class RankExchange {
 public:
  virtual ~RankExchange() = default;
  virtual int rank() const = 0;
  virtual int rank_count() const = 0;
  // This rank's index among the ranks on its host (one GPU per rank: the device to use).
  virtual int host_rank() const = 0;

  // From the whole set of particles (every rank reads the same case or frame): divides the domain
  // by cost and returns the particles of this rank's part.
  virtual ParticleState select_part(const ParticleState& all) = 0;
  // The same from a share of the particles (every rank a different share, together all of them,
  // each once; a share may be empty): divides the domain by the cost of all and sends every
  // particle to its owner, so that no rank needs to hold them all (a restart from a frame in
  // parts: each rank reads some of the parts). Collective.
  virtual ParticleState select_share(const ParticleState& share) = 0;
  // The division and the traffic so far for the log (collective: every rank calls it), e.g.
  // "3 ranks, slabs along x cut at 0.25, 0.61 m; 2 rebalances; 1200 particles changed rank
  // (40 body particles); halo 2100 particles per rank and step; exchanges 1.2 s on the slowest
  // rank".
  virtual std::string describe() = 0;

  // Before each step's sort. `state` holds this rank's particles and last step's halo
  // (halo[i] != 0); particles with drop[i] != 0 are removed. Sends the particles that left this
  // rank's part (with their springs) to their new owners, takes in those that entered it, may
  // move the part boundaries to even out the counts, and appends the new halo (halo[i] = 1).
  // `state` may also be only the particles outside interior() (with their halo and drop
  // entries): the result is then the set that replaces them.
  virtual void exchange(ParticleState& state, std::vector<std::uint8_t>& halo,
                        const std::vector<std::uint8_t>& drop, MemberSprings springs) = 0;
  // exchange() in three calls, so that the messages travel while the backend computes:
  // begin_exchange copies what it sends (the caller may change `state` and the springs of the
  // particles it keeps afterwards) and starts the messages, progress_exchange lets them advance
  // (call it now and then meanwhile), finish_exchange waits for them and leaves in `state` and
  // `halo` what exchange() would have (the springs of the migrants received are written then).
  // Every rank calls them in the same order.
  virtual void begin_exchange(const ParticleState& state, const std::vector<std::uint8_t>& halo,
                              const std::vector<std::uint8_t>& drop, MemberSprings springs) = 0;
  virtual void progress_exchange() = 0;
  virtual void finish_exchange(ParticleState& state, std::vector<std::uint8_t>& halo) = 0;
  // What the next exchange() needs to see (above).
  virtual ExchangeInterior interior() const = 0;
  // Whether `position` lies within `width` m of this rank's part (inside it too; through a
  // periodic boundary on a periodic axis).
  virtual bool near_part(const Vector3d& position, double width) const = 0;

  // Combined over all ranks in place; every rank gets the same bits.
  virtual void sum(double* values, std::size_t count) = 0;
  virtual void maximum(double* values, std::size_t count) = 0;
  virtual void minimum(double* values, std::size_t count) = 0;

  // One step's report from this rank's owned particles -> the run's: the lost particles of every
  // rank (in rank order), the first non-finite particle (lowest rank), summed overflow counts.
  virtual void combine_report(StepReport& report) = 0;

  // The owned particles of every rank, in rank order, on rank 0 (the others get none).
  virtual void gather_particles(ParticleState& state) = 0;
  // The springs of every member from its owner (owned[m] != 0 on the rank that owns member m), on
  // rank 0.
  virtual void gather_springs(std::vector<ContactRecord>& records,
                              const std::vector<std::uint8_t>& owned) = 0;
};

// Width of the halo for a kernel support of `support` m and, with bodies touching, a contact reach
// of `contact_reach` m: twice the larger, plus a quarter of it for the motion within a step
// (checked: RankExchange implementations stop the run when a particle outran it).
inline double halo_width(double support, double contact_reach) {
  const double reach = support > contact_reach ? support : contact_reach;
  return 2.25 * reach;
}

// Stops the run when the fastest particle of all ranks (`fastest` m/s) would move more than
// `limit` m in a step of `dt` s: the halo would no longer hold its neighbours.
inline void require_motion_within_halo(double fastest, double dt, double limit) {
  if (fastest * dt <= limit) return;
  throw std::runtime_error("a particle moves " + std::to_string(fastest * dt) +
                           " m in one step at " + std::to_string(fastest) + " m/s, more than the " +
                           std::to_string(limit) +
                           " m the halo between ranks allows; lower CFLnumber or run on one rank");
}

}  // namespace scree
