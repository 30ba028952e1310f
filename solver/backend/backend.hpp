// What every backend (OpenMP, CUDA) offers the time loop: hold the particles, advance them one
// step with the one physics, hand them back.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/backend/solver_settings.hpp"
#include "solver/bodies/body_system.hpp"
#include "solver/particles/particle_state.hpp"

namespace scree {

class RankExchange;  // rank_exchange.hpp

struct StepReport {
  double time_step = 0.0;          // the dt that was used
  bool time_step_clamped = false;  // the constraints asked for less than DtMin
  std::vector<LostParticle> lost;  // removed during this step
  // Set when a particle's state became NaN/Inf: the run must stop.
  bool non_finite = false;
  std::uint32_t non_finite_id = 0;
  Vector3d non_finite_position{};
  std::string non_finite_what;
  // Rigid bodies.
  int dem_substeps = 0;                // DEM sub-steps in this step (0: no bodies moving)
  std::uint64_t contact_overflow = 0;  // contacts beyond a particle's capacity (springs dropped)
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;
  // Takes the particles (any order); Verlet needs previous_velocity/previous_density filled.
  virtual void load(const ParticleState& state) = 0;
  // Takes the rigid bodies (before load; a case without bodies passes an empty system). Throws
  // std::runtime_error with the reason when this backend cannot move them.
  virtual void load_bodies(const bodies::BodySystem& system) = 0;
  // The bodies' current state and contact springs (unchanged arrays for an empty system).
  virtual void store_bodies(bodies::BodySystem& system) const = 0;
  // The current particles, in the backend's memory order (restart reproduces it exactly).
  virtual void store(ParticleState& state) const = 0;
  // On several ranks this rank's particles alone, where store() gathers every rank's on rank 0
  // (collective); on one rank the same as store().
  virtual void store_part(ParticleState& state) const { store(state); }
  virtual std::size_t particle_count() const = 0;
  // One time step from `time`; `step_index` selects Verlet's decoupling steps.
  virtual StepReport step(double time, std::uint64_t step_index) = 0;
  // Bytes of working memory per particle (host for OpenMP, device for CUDA).
  virtual double bytes_per_particle() const = 0;
  // Domain decomposition (rank_exchange.hpp): from the next load on, this backend advances one
  // rank's part of the domain and exchanges with the other ranks through `exchange`; `reach` is
  // the interaction radius (m) the halo was sized for. Throws when the backend cannot.
  virtual void join_ranks(RankExchange& /*exchange*/, double /*reach*/) {
    throw std::runtime_error(
        "the " + name() + " backend runs on one rank only; run several ranks with --backend cpu");
  }
};

std::unique_ptr<Backend> make_openmp_backend(const SolverSettings& settings);

}  // namespace scree
