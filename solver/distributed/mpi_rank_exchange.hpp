// RankExchange over MPI (docs/distributed.md): slabs along the longest axis (slab_decomposition),
// one exchange of migrants and halo per step (one round: MPI_Ialltoall of the counts, then
// MPI_Ialltoallv of the particles, which may run while the backend computes), the sums by
// MPI_Reduce and MPI_Bcast from rank 0 (the same bits on every rank whatever the reduction
// algorithm), and frames gathered on rank 0, so that a frame is the same file on any rank count and
// a restart may use another one.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "solver/backend/rank_exchange.hpp"
#include "solver/distributed/slab_decomposition.hpp"

namespace scree::distributed {

class MpiRankExchange final : public RankExchange {
 public:
  // Over `communicator`, for the neighbour-search grid `grid` and a halo `halo_width` m wide.
  MpiRankExchange(MPI_Comm communicator, const CellGrid& grid, double halo_width);
  ~MpiRankExchange() override;
  MpiRankExchange(const MpiRankExchange&) = delete;
  MpiRankExchange& operator=(const MpiRankExchange&) = delete;

  int rank() const override { return rank_; }
  int rank_count() const override { return rank_count_; }
  int host_rank() const override { return host_rank_; }
  const SlabDecomposition& decomposition() const { return decomposition_; }
  // Times the slab cuts moved (the run's rebalancing).
  std::uint64_t rebalance_count() const { return rebalance_count_; }

  ParticleState select_part(const ParticleState& all) override;
  ParticleState select_share(const ParticleState& share) override;
  // Collective: sums the exchange counts over the ranks.
  std::string describe() override;
  void exchange(ParticleState& state, std::vector<std::uint8_t>& halo,
                const std::vector<std::uint8_t>& drop, MemberSprings springs) override;
  void begin_exchange(const ParticleState& state, const std::vector<std::uint8_t>& halo,
                      const std::vector<std::uint8_t>& drop, MemberSprings springs) override;
  void progress_exchange() override;
  void finish_exchange(ParticleState& state, std::vector<std::uint8_t>& halo) override;
  ExchangeInterior interior() const override;
  bool near_part(const Vector3d& position, double width) const override;
  void sum(double* values, std::size_t count) override;
  void maximum(double* values, std::size_t count) override;
  void minimum(double* values, std::size_t count) override;
  void combine_report(StepReport& report) override;
  void gather_particles(ParticleState& state) override;
  void gather_springs(std::vector<ContactRecord>& records,
                      const std::vector<std::uint8_t>& owned) override;

  // The slabs balance cost: a fluid particle counts as kFluidCost solid ones. On cases/dambreak3d
  // at dp 0.02 on 2 ranks (docs/distributed.md) 1 gave 7.6e5 particle-steps/s, 3: 8.7e5, 6: 9.1e5,
  // 12: 9.5e5, 24: 9.5e5, 100: 9.3e5.
  static constexpr std::uint64_t kFluidCost = 12;
  // The slabs are cut again when the costliest part costs more than this over the mean (and at
  // most every kRebalanceInterval steps).
  static constexpr double kImbalanceTolerance = 1.10;
  static constexpr int kRebalanceInterval = 20;

 private:
  // Cost per layer along the split axis of this rank's `state` where `counted` (empty: all) is
  // nonzero; layer_costs sums it over all ranks.
  std::vector<std::uint64_t> local_layer_costs(const ParticleState& state,
                                               const std::vector<std::uint8_t>& counted) const;
  std::vector<std::uint64_t> layer_costs(const ParticleState& state,
                                         const std::vector<std::uint8_t>& counted) const;
  // Every kRebalanceInterval exchanges: cuts again from the particles of `state` with owned[i].
  void rebalance_if_uneven(const ParticleState& state, const std::vector<std::uint8_t>& owned);
  // Once the counts of a begun exchange have arrived: posts the blocks' MPI_Ialltoallv.
  void post_blocks();

  bool with_previous_ = false;  // select_share: the particles carry the Verlet fields
  struct PendingExchange;
  std::unique_ptr<PendingExchange> pending_;  // between begin_exchange and finish_exchange

  MPI_Comm communicator_;
  int rank_ = 0;
  int rank_count_ = 1;
  int host_rank_ = 0;
  double halo_width_ = 0.0;
  SlabDecomposition decomposition_;
  std::uint64_t steps_since_rebalance_ = 0;
  std::uint64_t rebalance_count_ = 0;
  // This rank's counts over the run: particles received from other ranks as owner (body
  // particles among them), halo copies received, exchanges.
  std::uint64_t migrants_received_ = 0;
  std::uint64_t body_migrants_received_ = 0;
  std::uint64_t halo_received_ = 0;
  std::uint64_t exchanges_ = 0;
  std::uint64_t overlapped_exchanges_ = 0;  // begun and finished in separate calls
  double exchange_seconds_ = 0.0;           // wall time inside the exchange calls (not overlapped)
};

}  // namespace scree::distributed
