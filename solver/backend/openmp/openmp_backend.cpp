// The CPU backend: OpenMP loops around the shared HOSTDEVICE physics (compute_fluid_rates and the
// integrator updates). Particles are re-sorted by cell once per step.
#include <omp.h>

#include <cmath>
#include <stdexcept>

#include "solver/backend/backend.hpp"
#include "solver/backend/particle_checks.hpp"
#include "solver/backend/time_step_choice.hpp"
#include "solver/integrators/symplectic.hpp"
#include "solver/integrators/time_step.hpp"
#include "solver/integrators/verlet.hpp"
#include "solver/neighbors/counting_sort.hpp"
#include "solver/physics/kernels/cubic_spline.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/sph/fluid_rates.hpp"

namespace scree {

namespace {

// Read-only view of the host arrays, as compute_fluid_rates expects.
struct HostParticleView {
  const Vector3d* positions;
  const Vector3f* velocities;
  const float* densities;
  const float* pressure_terms;  // P / rho^2
  const std::uint32_t* kinds;
  Vector3d position(std::uint32_t i) const { return positions[i]; }
  Vector3f velocity(std::uint32_t i) const { return velocities[i]; }
  float density(std::uint32_t i) const { return densities[i]; }
  float pressure_term(std::uint32_t i) const { return pressure_terms[i]; }
  std::uint32_t kind(std::uint32_t i) const { return kinds[i]; }
};

template <class T>
void apply_permutation(std::vector<T>& values, const std::vector<std::uint32_t>& permutation,
                       std::size_t kept, std::vector<T>& scratch) {
  if (values.empty()) return;
  scratch.resize(kept);
  const std::int64_t count = static_cast<std::int64_t>(kept);
#pragma omp parallel for schedule(static)
  for (std::int64_t j = 0; j < count; ++j) scratch[j] = values[permutation[j]];
  values.swap(scratch);
}

class OpenmpBackend final : public Backend {
 public:
  explicit OpenmpBackend(const SolverSettings& settings) : settings_(settings) {}

  std::string name() const override {
    return "openmp (" + std::to_string(omp_get_max_threads()) + " threads)";
  }

  void load(const ParticleState& state) override {
    state_ = state;
    if (settings_.step_algorithm == StepAlgorithm::verlet && state_.previous_velocity.empty()) {
      state_.previous_velocity = state_.velocity;
      state_.previous_density = state_.density;
    }
    drop_.assign(state_.size(), 0);
  }

  // Without the particles flagged by the last step's checks (they leave at the next sort).
  void store(ParticleState& state) const override { state = without_flagged(state_, drop_); }
  std::size_t particle_count() const override { return state_.size(); }

  double bytes_per_particle() const override {
    // id, kind, position, velocity, density, pressure, start state, rates, cell, permutation.
    double bytes = 4 + 4 + 24 + 12 + 4 + 4 + (24 + 12 + 4) + (12 + 4 + 4) + 4 + 4 + 1;
    if (settings_.step_algorithm == StepAlgorithm::verlet) bytes += 16;
    return bytes * 2.0;  // reorder scratch doubles the peak
  }

  StepReport step(double time, std::uint64_t step_index) override {
    StepReport report;
    sort_by_cell(report);
    FluidModel model = settings_.model;
    model.gravity = gravity_at(settings_, time);
    model.density_diffusion.gravity = model.gravity;
    if (settings_.step_algorithm == StepAlgorithm::symplectic) {
      step_symplectic(model, time, report);
    } else {
      step_verlet(model, time, step_index, report);
    }
    check_particles(time + report.time_step, report);
    return report;
  }

 private:
  void sort_by_cell(StepReport&) {
    const std::size_t count = state_.size();
    const CellGrid& grid = settings_.grid;
    const std::uint32_t cell_count = grid.cell_count();
    cell_of_particle_.resize(count);
    const std::int64_t n = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      cell_of_particle_[i] =
          drop_[i] ? cell_count : grid.linear_index(grid.cell_of(state_.position[i]));
    }
    counting_sort_by_cell(cell_of_particle_, cell_count, permutation_, cell_begin_);
    const std::size_t kept = cell_begin_[cell_count];
    apply_permutation(state_.id, permutation_, kept, scratch_u32_);
    apply_permutation(state_.kind, permutation_, kept, scratch_u32_);
    apply_permutation(state_.position, permutation_, kept, scratch_vector3d_);
    apply_permutation(state_.velocity, permutation_, kept, scratch_vector3f_);
    apply_permutation(state_.density, permutation_, kept, scratch_float_);
    apply_permutation(state_.previous_velocity, permutation_, kept, scratch_vector3f_);
    apply_permutation(state_.previous_density, permutation_, kept, scratch_float_);
    drop_.assign(kept, 0);
    // Cells holding fluid, for skipping dry wall particles.
    cell_has_fluid_.assign(cell_count, 0);
    for (std::size_t j = 0; j < kept; ++j) {
      if (is_fluid(state_.kind[j])) cell_has_fluid_[cell_of_particle_[permutation_[j]]] = 1;
    }
  }

  // Pressure from the equation of state, then the interaction pass; returns the dt constraints.
  TimeStepInputs compute_rates(const FluidModel& model) {
    const std::size_t count = state_.size();
    pressure_term_.resize(count);
    acceleration_.resize(count);
    density_rate_.resize(count);
    const std::int64_t n = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const float density = state_.density[i];
      pressure_term_[i] = model.equation_of_state.pressure(density) / (density * density);
    }

    const HostParticleView view{state_.position.data(), state_.velocity.data(),
                                state_.density.data(), pressure_term_.data(), state_.kind.data()};
    const CellNeighbourWalker walker{settings_.grid, cell_begin_.data()};
    double maximum_force = 0.0;
    double maximum_viscous_rate = 0.0;
    // Dynamic chunks: cost per particle varies (a dry wall particle is far cheaper than a fluid
    // one), and cell-sorted order clusters them; each particle is summed by one thread, so the
    // results do not depend on the schedule.
    auto run = [&](const auto& kernel) {
#pragma omp parallel for schedule(dynamic, 256) reduction(max : maximum_force, maximum_viscous_rate)
      for (std::int64_t i = 0; i < n; ++i) {
        // A wall particle with no fluid in the cells around it has zero rates (walls see only
        // fluid): skip the walk.
        if (!is_fluid(state_.kind[i]) &&
            !any_flagged_cell_around(settings_.grid, state_.position[i], cell_has_fluid_.data())) {
          acceleration_[i] = {0.0f, 0.0f, 0.0f};
          density_rate_[i] = 0.0f;
          continue;
        }
        const ParticleRates rates =
            compute_fluid_rates(static_cast<std::uint32_t>(i), view, walker, model, kernel);
        acceleration_[i] = rates.acceleration;
        density_rate_[i] = rates.density_rate;
        const double force = norm(rates.acceleration);
        if (force > maximum_force) maximum_force = force;
        if (rates.maximum_viscous_rate > maximum_viscous_rate)
          maximum_viscous_rate = rates.maximum_viscous_rate;
      }
    };
    const auto h = static_cast<float>(settings_.smoothing_length);
    if (settings_.kernel == KernelType::wendland_c2) {
      run(WendlandC2Kernel::make(h, settings_.dimensions));
    } else {
      run(CubicSplineKernel::make(h, settings_.dimensions));
    }
    return {maximum_force, maximum_viscous_rate};
  }

  void step_symplectic(const FluidModel& model, double time, StepReport& report) {
    const std::size_t count = state_.size();
    const std::int64_t n = static_cast<std::int64_t>(count);
    const double dt = choose_time_step(settings_, compute_rates(model), time, report);
    const float rho0 = model.equation_of_state.reference_density;
    start_position_ = state_.position;
    start_velocity_ = state_.velocity;
    start_density_ = state_.density;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const ParticleSnapshot half = symplectic_predictor(
          {state_.position[i], state_.velocity[i], state_.density[i]}, acceleration_[i],
          density_rate_[i], dt, is_fluid(state_.kind[i]), rho0);
      state_.position[i] = half.position;
      state_.velocity[i] = half.velocity;
      state_.density[i] = half.density;
    }
    compute_rates(model);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const ParticleSnapshot end = symplectic_corrector(
          {start_position_[i], start_velocity_[i], start_density_[i]}, state_.density[i],
          acceleration_[i], density_rate_[i], dt, is_fluid(state_.kind[i]), rho0);
      state_.position[i] = end.position;
      state_.velocity[i] = end.velocity;
      state_.density[i] = end.density;
    }
  }

  void step_verlet(const FluidModel& model, double time, std::uint64_t step_index,
                   StepReport& report) {
    const std::int64_t n = static_cast<std::int64_t>(state_.size());
    const double dt = choose_time_step(settings_, compute_rates(model), time, report);
    const float rho0 = model.equation_of_state.reference_density;
    const bool decoupling =
        (step_index + 1) % static_cast<std::uint64_t>(settings_.verlet_steps) == 0;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const ParticleSnapshot current{state_.position[i], state_.velocity[i], state_.density[i]};
      const ParticleSnapshot next = verlet_update(
          current, state_.previous_velocity[i], state_.previous_density[i], acceleration_[i],
          density_rate_[i], dt, decoupling, is_fluid(state_.kind[i]), rho0);
      state_.previous_velocity[i] = current.velocity;
      state_.previous_density[i] = current.density;
      state_.position[i] = next.position;
      state_.velocity[i] = next.velocity;
      state_.density[i] = next.density;
    }
  }

  // Periodic wrap, then flag particles that left the domain or the density range (removed at
  // the next sort) and detect non-finite states (the run stops).
  void check_particles(double time, StepReport& report) {
    const std::int64_t n = static_cast<std::int64_t>(state_.size());
    std::int64_t flagged = 0;
    std::int64_t first_non_finite = n;
    const ParticleLimits limits = make_particle_limits(settings_);
#pragma omp parallel for schedule(static) reduction(+ : flagged) reduction(min : first_non_finite)
    for (std::int64_t i = 0; i < n; ++i) {
      const ParticleStatus status = check_particle(limits, state_.kind[i], state_.position[i],
                                                   state_.velocity[i], state_.density[i]);
      if (status == ParticleStatus::non_finite) {
        if (i < first_non_finite) first_non_finite = i;
      } else if (status != ParticleStatus::ok) {
        drop_[i] = static_cast<std::uint8_t>(status);
        ++flagged;
      }
    }
    if (first_non_finite < n) {
      const std::int64_t i = first_non_finite;
      report.non_finite = true;
      report.non_finite_id = state_.id[i];
      report.non_finite_position = state_.position[i];
      report.non_finite_what =
          describe_non_finite(state_.position[i], state_.velocity[i], state_.density[i]);
      return;
    }
    if (flagged == 0) return;
    for (std::int64_t i = 0; i < n; ++i) {
      if (!drop_[i]) continue;
      report.lost.push_back(make_lost_particle(state_.id[i], state_.position[i], state_.velocity[i],
                                               state_.density[i], time, drop_[i]));
    }
  }

  SolverSettings settings_;
  ParticleState state_;
  std::vector<std::uint8_t> drop_;
  std::vector<std::uint8_t> cell_has_fluid_;
  std::vector<float> pressure_term_;  // P / rho^2 per particle, for the momentum equation
  std::vector<Vector3f> acceleration_;
  std::vector<float> density_rate_;
  std::vector<Vector3d> start_position_;
  std::vector<Vector3f> start_velocity_;
  std::vector<float> start_density_;
  std::vector<std::uint32_t> cell_of_particle_;
  std::vector<std::uint32_t> permutation_;
  std::vector<std::uint32_t> cell_begin_;
  std::vector<std::uint32_t> scratch_u32_;
  std::vector<Vector3d> scratch_vector3d_;
  std::vector<Vector3f> scratch_vector3f_;
  std::vector<float> scratch_float_;
};

}  // namespace

std::unique_ptr<Backend> make_openmp_backend(const SolverSettings& settings) {
  return std::make_unique<OpenmpBackend>(settings);
}

}  // namespace scree
