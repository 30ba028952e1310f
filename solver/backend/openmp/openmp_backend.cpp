// The CPU backend: OpenMP loops around the shared HOSTDEVICE physics (the pair terms of
// compute_fluid_rates, evaluated after a vectorised candidate filter: candidate_filter.hpp; the
// integrator updates). Particles are re-sorted by cell once per step. With particle shifting
// (shifting.hpp) the pass before the position update (symplectic: the half-step pass; Verlet:
// the step's only pass) also sums grad C and div r, and the update adds the shift. With
// TensileCorrection > 0 every pass adds Monaghan's artificial stress (tensile_correction.hpp).
// On several ranks (rank_exchange.hpp) each step starts with the exchange of migrants and halo;
// the halo particles are advanced with the others but enter no check, bound or body load.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "solver/backend/backend.hpp"
#include "solver/backend/openmp/candidate_filter.hpp"
#include "solver/backend/openmp/openmp_rigid_bodies.hpp"
#include "solver/backend/openmp/particle_selection.hpp"
#include "solver/backend/particle_checks.hpp"
#include "solver/backend/rank_exchange.hpp"
#include "solver/backend/time_step_choice.hpp"
#include "solver/integrators/symplectic.hpp"
#include "solver/integrators/time_step.hpp"
#include "solver/integrators/verlet.hpp"
#include "solver/neighbors/counting_sort.hpp"
#include "solver/physics/bodies/body_loads.hpp"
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
  const std::uint32_t* ids;
  Vector3d position(std::uint32_t i) const { return positions[i]; }
  Vector3f velocity(std::uint32_t i) const { return velocities[i]; }
  float density(std::uint32_t i) const { return densities[i]; }
  float pressure_term(std::uint32_t i) const { return pressure_terms[i]; }
  std::uint32_t kind(std::uint32_t i) const { return kinds[i]; }
  std::uint32_t id(std::uint32_t i) const { return ids[i]; }
};

// What an interaction pass bounds the step with: the fluid's inputs and the contacts' own limit.
struct PassLimits {
  TimeStepInputs fluid;
  double contact_time_step = 1e300;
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
  explicit OpenmpBackend(const SolverSettings& settings) : settings_(settings) {
    for (int axis = 0; axis < 3; ++axis) {
      if (settings.grid.search_range[axis] > 2)  // the candidate filter's run list holds k <= 2
        throw std::invalid_argument("CellDivisions must be 1 or 2");
    }
  }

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
    halo_.assign(state_.size(), 0);
    exchanged_ahead_ = false;
  }

  void join_ranks(RankExchange& exchange, double reach) override {
    exchange_ = &exchange;
    // Per step a particle may move an eighth of the reach (halo_width's motion allowance covers
    // the two passes).
    motion_limit_ = 0.125 * reach;
    reach_ = reach;
    bodies_.join_ranks(exchange);
  }

  void load_bodies(const bodies::BodySystem& system) override {
    if (system.body_count() > 0 && system.algorithm != bodies::RigidAlgorithm::fixed &&
        settings_.step_algorithm != StepAlgorithm::symplectic) {
      throw std::runtime_error(
          "moving rigid bodies need StepAlgorithm=\"symplectic\" (their Newton-Euler update "
          "follows its predictor and corrector); change StepAlgorithm or set "
          "RigidAlgorithm=\"fixed\"");
    }
    bodies_.load(system, settings_);
  }
  void store_bodies(bodies::BodySystem& system) const override {
    if (bodies_.body_count() == 0) return;
    system = bodies_.system();
    if (exchange_) exchange_->gather_springs(system.contacts, bodies_.owned_members());
  }

  // Without the particles flagged by the last step's checks (they leave at the next sort); on
  // several ranks without the halo, every rank's particles on rank 0.
  void store(ParticleState& state) const override {
    store_part(state);
    if (exchange_) exchange_->gather_particles(state);
  }
  void store_part(ParticleState& state) const override {
    if (!exchange_) {
      state = without_flagged(state_, drop_);
      return;
    }
    std::vector<std::uint8_t> left_out(state_.size());
    for (std::size_t i = 0; i < state_.size(); ++i) left_out[i] = drop_[i] | halo_[i];
    state = without_flagged(state_, left_out);
  }
  // The particles this rank advances for the run (its halo aside).
  std::size_t particle_count() const override {
    if (!exchange_) return state_.size();
    std::size_t owned = 0;
    for (const std::uint8_t in_halo : halo_) owned += in_halo ? 0 : 1;
    return owned;
  }

  double bytes_per_particle() const override {
    // id, kind, position, velocity, density, pressure, start state, rates, cell, permutation.
    double bytes = 4 + 4 + 24 + 12 + 4 + 4 + (24 + 12 + 4) + (12 + 4 + 4) + 4 + 4 + 1;
    // Not reordered: the sorted cell and the pre-filter's copy (cell-relative float position,
    // cell x index, fluid mask, 32-byte neighbour record).
    const double filter_bytes = 4 + 12 + 4 + 4 + 32;
    if (settings_.step_algorithm == StepAlgorithm::verlet) bytes += 16;
    const double shift_bytes = shifting() ? 12 : 0;   // shift velocity (not reordered)
    return bytes * 2.0 + shift_bytes + filter_bytes;  // reorder scratch doubles the peak
  }

  StepReport step(double time, std::uint64_t step_index) override {
    StepReport report;
    if (exchange_ && !exchanged_ahead_) {
      exchange_->exchange(state_, halo_, drop_, member_springs());
      drop_.assign(state_.size(), 0);
    }
    exchanged_ahead_ = false;
    sort_by_cell(report);
    list_rank_groups();
    checked_ = false;
    FluidModel model = settings_.model;
    model.gravity = gravity_at(settings_, time);
    model.density_diffusion.gravity = model.gravity;
    if (settings_.step_algorithm == StepAlgorithm::symplectic) {
      step_symplectic(model, time, report);
    } else {
      step_verlet(model, time, step_index, report);
    }
    if (!checked_) check_particles(owned_selection(), time + report.time_step, report);
    if (exchange_) exchange_->combine_report(report);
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
    apply_permutation(halo_, permutation_, kept, scratch_u8_);
    drop_.assign(kept, 0);
    sorted_cell_.resize(kept);
    const std::int64_t kept_count = static_cast<std::int64_t>(kept);
#pragma omp parallel for schedule(static)
    for (std::int64_t j = 0; j < kept_count; ++j)
      sorted_cell_[j] = cell_of_particle_[permutation_[j]];
    if (bodies_.moving()) bodies_.index_members(state_, halo_);
    // Cells holding fluid, for skipping dry wall particles.
    cell_has_fluid_.assign(cell_count, 0);
    for (std::size_t j = 0; j < kept; ++j) {
      if (is_fluid(state_.kind[j])) cell_has_fluid_[cell_of_particle_[permutation_[j]]] = 1;
    }
  }

  bool shifting() const {
    return settings_.model.shifting.mode != ShiftingMode::none;
  }

  // Pressure from the equation of state, then the interaction pass (SPH for every particle, and
  // for body particles the DEM contacts too: `spring_dt` and `commit_dt` as in
  // compute_dem_contacts); returns the dt constraints. With `with_shifting` the pass also leaves
  // each fluid particle's shift velocity (shifting_velocity at the pass's velocity) in
  // shift_velocity_ (zero for solids). With TensileCorrection > 0 (model.tensile_correction) the
  // fluid-fluid pressure terms get the artificial stress.
  PassLimits compute_rates(const FluidModel& model, float spring_dt = 0.0f, float commit_dt = -1.0f,
                           StepReport* report = nullptr, bool with_shifting = false) {
    prepare_pass(model, with_shifting);
    return evaluate_rates(model, ParticleSelection::all(static_cast<std::int64_t>(state_.size())),
                          spring_dt, commit_dt, report, with_shifting);
  }

  // What every pass starts with: P / rho^2 per particle, the candidate filter's float copy and,
  // with contacts, the contact candidates.
  void prepare_pass(const FluidModel& model, bool with_shifting) {
    const std::size_t count = state_.size();
    pressure_term_.resize(count);
    acceleration_.resize(count);
    density_rate_.resize(count);
    if (with_shifting) shift_velocity_.resize(count);
    const std::int64_t n = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      pressure_term_[i] = model.equation_of_state.pressure_term(state_.density[i]);
    local_positions_.refresh(state_.position, state_.velocity, state_.density, pressure_term_,
                             state_.kind, sorted_cell_, settings_.grid);
    if (bodies_.contacts()) bodies_.count_pass(host_view(), cell_walker());
  }

  HostParticleView host_view() const {
    return {state_.position.data(), state_.velocity.data(), state_.density.data(),
            pressure_term_.data(),  state_.kind.data(),     state_.id.data()};
  }
  CellNeighbourWalker cell_walker() const {
    return {settings_.grid, cell_begin_.data()};
  }

  // The pass over `selection` only (prepare_pass must have run since the particles last moved);
  // the others keep the rates they had.
  PassLimits evaluate_rates(const FluidModel& model, const ParticleSelection& selection,
                            float spring_dt, float commit_dt, StepReport* report,
                            bool with_shifting) {
    const std::int64_t n = selection.count;
    const HostParticleView view = host_view();
    const CellNeighbourWalker walker = cell_walker();
    const bool moving_bodies = bodies_.moving();
    const bool contacts = bodies_.contacts();
    const DemModel dem = bodies_.system().dem_model();
    const float body_particle_mass = model.boundary_particle_mass;
    const bool gamma_is_seven = model.equation_of_state.gamma_is_seven;
    double maximum_force = 0.0;
    double maximum_viscous_rate = 0.0;
    double contact_time_step = 1e300;
    std::uint64_t overflow = 0;
    // Dynamic chunks: cost per particle varies (a dry wall particle is far cheaper than a fluid
    // one), and cell-sorted order clusters them; each particle is summed by one thread, so the
    // results do not depend on the schedule.
    auto run = [&](const auto& kernel, auto shifting_switch, auto tensile_switch) {
      constexpr bool kShifting = decltype(shifting_switch)::value;
      constexpr bool kTensile = decltype(tensile_switch)::value;
#pragma omp parallel for schedule(dynamic, 256) \
    reduction(max : maximum_force, maximum_viscous_rate) reduction(min : contact_time_step) \
    reduction(+ : overflow)
      for (std::int64_t k = 0; k < n; ++k) {
        const std::int64_t i = selection[k];
        const ParticleType type = particle_type(state_.kind[i]);
        const bool owned = halo_[i] == 0;  // halo particles bound nothing
        ParticleRates rates{{0.0f, 0.0f, 0.0f}, 0.0f, 0.0f, {}};
        // A solid particle with no fluid in the cells around it has zero SPH rates (solids see
        // only fluid): skip the walk.
        if (type == ParticleType::fluid ||
            any_flagged_cell_around(settings_.grid, state_.position[i], cell_has_fluid_.data())) {
          if (gamma_is_seven) {
            rates = compute_fluid_rates_filtered<kShifting, kTensile, TaitExponent::seven>(
                static_cast<std::uint32_t>(i), view, walker, local_positions_, model, kernel);
          } else {
            rates = compute_fluid_rates_filtered<kShifting, kTensile, TaitExponent::any>(
                static_cast<std::uint32_t>(i), view, walker, local_positions_, model, kernel);
          }
        }
        if constexpr (kShifting) {
          shift_velocity_[i] = type == ParticleType::fluid
                                   ? shifting_velocity(model.shifting, model.smoothing_length,
                                                       rates.shifting, state_.velocity[i])
                                   : Vector3f{0.0f, 0.0f, 0.0f};
        }
        density_rate_[i] = rates.density_rate;
        if (owned && rates.maximum_viscous_rate > maximum_viscous_rate)
          maximum_viscous_rate = rates.maximum_viscous_rate;
        if (type == ParticleType::body && moving_bodies) {
          const std::uint32_t member = bodies_.member_of(state_.id[i]);
          bodies_.fluid_force[member] = body_particle_mass * rates.acceleration;
          if (contacts && owned) {
            const DemParticleResult result = compute_dem_contacts(
                static_cast<std::uint32_t>(i), view, bodies_.candidate_walker(member), dem,
                bodies_.history_in(member), bodies_.history_out(member), spring_dt, commit_dt);
            bodies_.contact_force[member] = result.force;
            bodies_.contact_weight[member] = result.contact_weight;
            if (result.time_step < contact_time_step) contact_time_step = result.time_step;
            overflow += result.overflow;
          }
          acceleration_[i] = {0.0f, 0.0f, 0.0f};  // body particles follow their body
          continue;
        }
        acceleration_[i] = type == ParticleType::fluid ? rates.acceleration : Vector3f{0, 0, 0};
        const double force = norm(acceleration_[i]);
        if (owned && force > maximum_force) maximum_force = force;
      }
    };
    const auto h = static_cast<float>(settings_.smoothing_length);
    const bool with_tensile = model.tensile_correction.epsilon > 0.0f;
    auto run_tensile = [&](const auto& kernel, auto shifting_switch) {
      if (with_tensile) {
        run(kernel, shifting_switch, std::true_type{});
      } else {
        run(kernel, shifting_switch, std::false_type{});
      }
    };
    auto run_kernel = [&](const auto& kernel) {
      if (with_shifting) {
        run_tensile(kernel, std::true_type{});
      } else {
        run_tensile(kernel, std::false_type{});
      }
    };
    if (settings_.kernel == KernelType::wendland_c2) {
      run_kernel(WendlandC2Kernel::make(h, settings_.dimensions));
    } else {
      run_kernel(CubicSplineKernel::make(h, settings_.dimensions));
    }
    if (report) report->contact_overflow += overflow;
    return {{maximum_force, maximum_viscous_rate}, contact_time_step};
  }

  // On several ranks: every rank's bounds of the pass, so that all take the same step.
  PassLimits combined(PassLimits limits) const {
    if (!exchange_) return limits;
    double maxima[2] = {limits.fluid.maximum_force_per_mass, limits.fluid.maximum_viscous_rate};
    exchange_->maximum(maxima, 2);
    exchange_->minimum(&limits.contact_time_step, 1);
    return {{maxima[0], maxima[1]}, limits.contact_time_step};
  }

  // On several ranks: stops the run when a particle would move further in this step than the
  // halo allows for (the halo was sized for interaction radius / 8 per step).
  void check_motion_within_halo(double dt) const {
    if (!exchange_) return;
    const std::int64_t n = static_cast<std::int64_t>(state_.size());
    double fastest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : fastest)
    for (std::int64_t i = 0; i < n; ++i) {
      if (halo_[i] == 0) fastest = std::max(fastest, static_cast<double>(norm(state_.velocity[i])));
    }
    exchange_->maximum(&fastest, 1);
    require_motion_within_halo(fastest, dt, motion_limit_);
  }

  // On several ranks, after the sort: the owned particles, and the halo split by whether its
  // first-pass rates are needed. The second pass evaluates owned particles at their half-step
  // positions; their neighbours lie within one reach of the part (plus half a step's motion,
  // at most motion_limit_ / 2), and the predictor moved those with first-pass rates that need
  // neighbours one reach further, all within the halo's 2.25 reaches. Halo particles beyond
  // reach + 2 motion_limit_ of the part affect no owned result: their pass is skipped.
  void list_rank_groups() {
    owned_.clear();
    first_pass_.clear();
    far_halo_.clear();
    if (!exchange_) return;
    const double first_pass_width = reach_ + 2.0 * motion_limit_;
    for (std::uint32_t i = 0; i < state_.size(); ++i) {
      if (halo_[i] == 0) {
        owned_.push_back(i);
        first_pass_.push_back(i);
      } else if (exchange_->near_part(state_.position[i], first_pass_width)) {
        first_pass_.push_back(i);
      } else {
        far_halo_.push_back(i);
      }
    }
  }
  ParticleSelection owned_selection() const {
    return exchange_ ? ParticleSelection::listed(owned_)
                     : ParticleSelection::all(static_cast<std::int64_t>(state_.size()));
  }
  ParticleSelection first_pass_selection() const {
    return exchange_ ? ParticleSelection::listed(first_pass_)
                     : ParticleSelection::all(static_cast<std::int64_t>(state_.size()));
  }
  // Particles whose pass was skipped move with zero rates (they affect no owned result).
  void clear_rates(const std::vector<std::uint32_t>& indices) {
    for (const std::uint32_t i : indices) {
      acceleration_[i] = {0.0f, 0.0f, 0.0f};
      density_rate_[i] = 0.0f;
    }
  }

  // The symplectic corrector (and the shift) for `selection`.
  void correct(const FluidModel& model, const ParticleSelection& selection, double dt,
               bool with_shifting) {
    const float rho0 = model.equation_of_state.reference_density;
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < selection.count; ++k) {
      const std::int64_t i = selection[k];
      const ParticleSnapshot end = symplectic_corrector(
          {start_position_[i], start_velocity_[i], start_density_[i]}, state_.density[i],
          acceleration_[i], density_rate_[i], dt, is_fluid(state_.kind[i]), rho0);
      state_.position[i] = end.position;
      if (with_shifting && is_fluid(state_.kind[i]))
        state_.position[i] += shifting_displacement(model.shifting, shift_velocity_[i], dt);
      state_.velocity[i] = end.velocity;
      state_.density[i] = end.density;
    }
  }

  // The members' current springs, which travel with a body particle that changes rank (none
  // without contacts). commit_history swaps the arrays: take them after it.
  MemberSprings member_springs() {
    if (!bodies_.contacts()) return {};
    bodies::BodySystem& system = bodies_.system();
    return {system.contacts.data(), system.first_member_id,
            static_cast<std::uint32_t>(system.member_count())};
  }

  // Whether this step's second half may overlap the next exchange: several ranks and not the
  // exchange that may cut the slabs again (it must see every particle).
  bool can_overlap_exchange() const {
    return exchange_ && !exchange_->interior().everything;
  }

  // The second pass, the corrector and the checks in two groups, with the next step's exchange
  // between them (docs/distributed.md, "Overlap"): the owned particles that start the step
  // within 2 motion_limit_ of the exchange's interior boundaries, or outside the interior, go
  // first and are handed to begin_exchange; the rest (they end the step inside the interior,
  // where the exchange leaves them alone) are computed while the messages travel. The next step
  // then starts without an exchange. With moving bodies every body particle's pass comes first:
  // `advance_bodies` (the loads summed over the ranks, the bodies' step) needs all of them
  // before any member is handed over; then every member's corrector (which leaves it only its
  // density) and their placement at the end pose, and their springs travel.
  void second_half_overlapped(const FluidModel& model, double dt, bool with_shifting,
                              float commit_dt, double check_time, StepReport& report,
                              const std::function<void()>& advance_bodies) {
    const ExchangeInterior interior = exchange_->interior();
    const double margin = 2.0 * motion_limit_;
    near_cut_.clear();
    inside_.clear();
    inside_members_.clear();
    for (const std::uint32_t i : owned_) {
      const double c = component(start_position_[i], interior.axis);
      if (c < interior.lower + margin || c >= interior.upper - margin) {
        near_cut_.push_back(i);
      } else if (advance_bodies && particle_type(state_.kind[i]) == ParticleType::body) {
        inside_members_.push_back(i);
      } else {
        inside_.push_back(i);
      }
    }
    const auto half_dt = static_cast<float>(0.5 * dt);
    const ParticleSelection near_cut = ParticleSelection::listed(near_cut_);
    const ParticleSelection inside_members = ParticleSelection::listed(inside_members_);
    evaluate_rates(model, near_cut, half_dt, commit_dt, &report, with_shifting);
    if (advance_bodies) {
      evaluate_rates(model, inside_members, half_dt, commit_dt, &report, with_shifting);
      advance_bodies();
      correct(model, inside_members, dt, with_shifting);
    }
    correct(model, near_cut, dt, with_shifting);
    if (advance_bodies) bodies_.place_particles(bodies_.system().states, state_);
    check_particles(near_cut, check_time, report);
    std::vector<std::uint8_t> stays(state_.size(), 1);
    for (const std::uint32_t i : near_cut_) stays[i] = 0;
    const ParticleState leaving = without_flagged(state_, stays);  // in near_cut_'s order
    std::vector<std::uint8_t> leaving_drop(near_cut_.size(), 0);
    for (std::size_t k = 0; k < near_cut_.size(); ++k) {
      const std::uint32_t i = near_cut_[k];
      const Vector3d& p = state_.position[i];
      const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      leaving_drop[k] = drop_[i] != 0 || !finite;  // a non-finite one stops the run after the step
    }
    exchange_->begin_exchange(leaving, std::vector<std::uint8_t>(near_cut_.size(), 0), leaving_drop,
                              advance_bodies ? member_springs() : MemberSprings{});
    const ParticleSelection inside = ParticleSelection::listed(inside_);
    const std::int64_t chunk = std::max<std::int64_t>(4096, inside.count / 16);
    for (std::int64_t begin = 0; begin < inside.count; begin += chunk) {
      evaluate_rates(model, inside.slice(begin, std::min(inside.count, begin + chunk)), half_dt,
                     -1.0f, &report, with_shifting);
      exchange_->progress_exchange();
    }
    correct(model, inside, dt, with_shifting);
    check_particles(inside_members, check_time, report);
    check_particles(inside, check_time, report);
    inside_.insert(inside_.end(), inside_members_.begin(), inside_members_.end());
    for (const std::uint32_t i : inside_) {
      const double c = component(state_.position[i], interior.axis);
      if (drop_[i] == 0 && std::isfinite(c) && (c < interior.lower || c >= interior.upper)) {
        throw std::runtime_error(
            "a particle moved more than " + std::to_string(margin) +
            " m in one step, further than the exchange between ranks allows for; lower "
            "CFLnumber or run on one rank");
      }
    }
    ParticleState incoming;
    std::vector<std::uint8_t> incoming_halo;
    exchange_->finish_exchange(incoming, incoming_halo);
    // The group handed over and the old halo leave at the next sort; what came back joins. A
    // non-finite particle stayed out of the exchange and stays here, for the final frame.
    for (std::size_t k = 0; k < near_cut_.size(); ++k) {
      const std::uint32_t i = near_cut_[k];
      if (leaving_drop[k] && drop_[i] == 0) continue;
      halo_[i] = 1;
      drop_[i] = 1;
    }
    for (std::size_t i = 0; i < state_.size(); ++i)
      if (halo_[i]) drop_[i] = 1;
    for (std::size_t k = 0; k < incoming.size(); ++k) {
      state_.id.push_back(incoming.id[k]);
      state_.kind.push_back(incoming.kind[k]);
      state_.position.push_back(incoming.position[k]);
      state_.velocity.push_back(incoming.velocity[k]);
      state_.density.push_back(incoming.density[k]);
      halo_.push_back(incoming_halo[k]);
      drop_.push_back(0);
    }
    checked_ = true;
    exchanged_ahead_ = true;
  }

  void step_symplectic(const FluidModel& model, double time, StepReport& report) {
    const std::size_t count = state_.size();
    const std::int64_t n = static_cast<std::int64_t>(count);
    prepare_pass(model, false);
    const PassLimits limits =
        combined(evaluate_rates(model, first_pass_selection(), 0.0f, -1.0f, &report, false));
    clear_rates(far_halo_);
    double dt = choose_time_step(settings_, limits.fluid, time, report);
    const bool moving_bodies = bodies_.moving();
    const bool contacts = bodies_.contacts();
    int substeps = 1;
    std::vector<RigidBodyState> body_start;
    std::vector<BodyLoad> fluid_loads, contact_loads;
    if (contacts) dt = limit_for_contacts(dt, limits.contact_time_step, substeps, report);
    check_motion_within_halo(dt);
    if (moving_bodies) {
      body_start = bodies_.system().states;
      bodies_.sum_loads(body_start, true, contacts, fluid_loads, contact_loads);
      if (!contacts) contact_loads.assign(bodies_.body_count(), BodyLoad{});
    }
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
    std::vector<RigidBodyState> body_half;
    if (moving_bodies) {
      const std::vector<BodyLoad> loads =
          bodies_.total_loads(fluid_loads, contact_loads, model.gravity);
      body_half.resize(body_start.size());
      for (std::size_t b = 0; b < body_start.size(); ++b)
        body_half[b] =
            rigid_body_half_state(body_start[b], bodies_.system().inertia[b], loads[b], dt);
      bodies_.place_particles(body_half, state_);
    }
    // With one sub-step the half-state pass's contacts are the step's; otherwise the sub-steps
    // advance the springs.
    const float commit_dt = contacts && substeps == 1 ? static_cast<float>(dt) : -1.0f;
    const bool with_shifting = shifting();
    // The second pass and the corrector skip the halo: its copies are replaced at the next
    // exchange.
    prepare_pass(model, with_shifting);
    // The bodies' second half, once every member has its second-pass force: the loads summed
    // (over the ranks too), the full step (or the DEM sub-steps). The members are placed at the
    // end pose after their corrector, which leaves them only their density.
    auto advance_bodies = [&] {
      bodies_.sum_loads(body_half, true, contacts && substeps == 1, fluid_loads, contact_loads);
      if (!contacts) contact_loads.assign(bodies_.body_count(), BodyLoad{});
      std::vector<RigidBodyState> body_end;
      if (substeps == 1) {
        if (contacts) bodies_.commit_history();
        const std::vector<BodyLoad> loads =
            bodies_.total_loads(fluid_loads, contact_loads, model.gravity);
        body_end.resize(body_start.size());
        for (std::size_t b = 0; b < body_start.size(); ++b)
          body_end[b] = rigid_body_full_step(body_start[b], body_half[b],
                                             bodies_.system().inertia[b], loads[b], dt);
      } else {
        body_end = contact_substeps(model, body_start, fluid_loads, dt, substeps, report);
      }
      wrap_body_centres(body_end);
      bodies_.system().states = body_end;
      report.dem_substeps = substeps;
    };
    if (can_overlap_exchange()) {
      second_half_overlapped(model, dt, with_shifting, commit_dt, time + dt, report,
                             moving_bodies ? std::function<void()>(advance_bodies) : nullptr);
    } else {
      evaluate_rates(model, owned_selection(), static_cast<float>(0.5 * dt), commit_dt, &report,
                     with_shifting);
      if (moving_bodies) advance_bodies();
      correct(model, owned_selection(), dt, with_shifting);
      if (moving_bodies) bodies_.place_particles(bodies_.system().states, state_);
    }
  }

  // The contact time step bounds the step: directly (RigidSubstepsMax = 1), or through the
  // number of DEM sub-steps inside it, at most RigidSubstepsMax.
  double limit_for_contacts(double dt, double contact_time_step, int& substeps,
                            StepReport& report) {
    const double limited =
        dem_substep_plan(dt, contact_time_step, bodies_.substeps_max(), substeps);
    if (limited != dt) report.time_step = limited;
    return limited;
  }

  // The DEM sub-steps of one fluid step (solver/bodies/README.md): the bodies advance from the
  // step's start in `substeps` steps of dt / substeps, each a half state, a contact pass there and
  // a full step, with the fluid's load held at its half-step value.
  std::vector<RigidBodyState> contact_substeps(const FluidModel& model,
                                               const std::vector<RigidBodyState>& start,
                                               const std::vector<BodyLoad>& fluid_loads, double dt,
                                               int substeps, StepReport& report) {
    const double substep = dt / substeps;
    const HostParticleView view{state_.position.data(), state_.velocity.data(),
                                state_.density.data(),  pressure_term_.data(),
                                state_.kind.data(),     state_.id.data()};
    const CellNeighbourWalker walker{settings_.grid, cell_begin_.data()};
    const bodies::BodySystem& system = bodies_.system();
    std::vector<RigidBodyState> states = start;
    std::vector<RigidBodyState> half(start.size());
    std::vector<BodyLoad> contact_loads(start.size());
    std::vector<BodyLoad> unused;
    for (std::size_t b = 0; b < start.size(); ++b)
      contact_loads[b] = {system.dem_force[b], system.dem_torque[b]};
    for (int k = 0; k < substeps; ++k) {
      std::vector<BodyLoad> loads = bodies_.total_loads(fluid_loads, contact_loads, model.gravity);
      for (std::size_t b = 0; b < states.size(); ++b)
        half[b] = rigid_body_half_state(states[b], system.inertia[b], loads[b], substep);
      bodies_.place_particles(half, state_);
      bodies_.contact_pass(view, walker, static_cast<float>(0.5 * substep),
                           static_cast<float>(substep), report.contact_overflow);
      bodies_.commit_history();
      bodies_.sum_loads(half, false, true, unused, contact_loads);
      loads = bodies_.total_loads(fluid_loads, contact_loads, model.gravity);
      for (std::size_t b = 0; b < states.size(); ++b)
        states[b] = rigid_body_full_step(states[b], half[b], system.inertia[b], loads[b], substep);
    }
    return states;
  }

  // Centres on periodic axes stay inside the domain (the particles are wrapped one by one).
  void wrap_body_centres(std::vector<RigidBodyState>& states) const {
    const ParticleLimits limits = make_particle_limits(settings_);
    for (RigidBodyState& body : states) {
      wrap_or_check_axis(body.centre.x, limits.domain_min.x, limits.domain_max.x,
                         limits.periodic[0]);
      wrap_or_check_axis(body.centre.y, limits.domain_min.y, limits.domain_max.y,
                         limits.periodic[1]);
      wrap_or_check_axis(body.centre.z, limits.domain_min.z, limits.domain_max.z,
                         limits.periodic[2]);
    }
  }

  void step_verlet(const FluidModel& model, double time, std::uint64_t step_index,
                   StepReport& report) {
    const bool with_shifting = shifting();
    // The halo's rates and update are not needed: its copies are replaced at the next exchange.
    prepare_pass(model, with_shifting);
    const ParticleSelection owned = owned_selection();
    const double dt = choose_time_step(
        settings_,
        combined(evaluate_rates(model, owned, 0.0f, -1.0f, nullptr, with_shifting)).fluid, time,
        report);
    check_motion_within_halo(dt);
    const float rho0 = model.equation_of_state.reference_density;
    const bool decoupling =
        (step_index + 1) % static_cast<std::uint64_t>(settings_.verlet_steps) == 0;
    const std::int64_t n = owned.count;
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) {
      const std::int64_t i = owned[k];
      const ParticleSnapshot current{state_.position[i], state_.velocity[i], state_.density[i]};
      const ParticleSnapshot next = verlet_update(
          current, state_.previous_velocity[i], state_.previous_density[i], acceleration_[i],
          density_rate_[i], dt, decoupling, is_fluid(state_.kind[i]), rho0);
      state_.previous_velocity[i] = current.velocity;
      state_.previous_density[i] = current.density;
      state_.position[i] = next.position;
      if (with_shifting && is_fluid(state_.kind[i]))
        state_.position[i] += shifting_displacement(model.shifting, shift_velocity_[i], dt);
      state_.velocity[i] = next.velocity;
      state_.density[i] = next.density;
    }
  }

  // Periodic wrap, then flag particles that left the domain or the density range (removed at
  // the next sort) and detect non-finite states (the run stops).
  void check_particles(const ParticleSelection& selection, double time, StepReport& report) {
    const std::int64_t n = static_cast<std::int64_t>(state_.size());
    std::int64_t flagged = 0;
    std::int64_t first_non_finite = n;
    const ParticleLimits limits = make_particle_limits(settings_);
#pragma omp parallel for schedule(static) reduction(+ : flagged) reduction(min : first_non_finite)
    for (std::int64_t k = 0; k < selection.count; ++k) {
      const std::int64_t i = selection[k];
      if (halo_[i]) continue;  // the owner checks it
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
      if (report.non_finite) return;  // an earlier group had one
      report.non_finite = true;
      report.non_finite_id = state_.id[i];
      report.non_finite_position = state_.position[i];
      report.non_finite_what =
          describe_non_finite(state_.position[i], state_.velocity[i], state_.density[i]);
      return;
    }
    if (flagged == 0) return;
    for (std::int64_t k = 0; k < selection.count; ++k) {
      const std::int64_t i = selection[k];
      if (!drop_[i] || halo_[i]) continue;
      report.lost.push_back(make_lost_particle(state_.id[i], state_.position[i], state_.velocity[i],
                                               state_.density[i], time, drop_[i]));
    }
  }

  SolverSettings settings_;
  ParticleState state_;
  OpenmpRigidBodies bodies_;
  std::vector<std::uint8_t> drop_;
  std::vector<std::uint8_t> halo_;    // 1: a copy of another rank's particle (several ranks)
  RankExchange* exchange_ = nullptr;  // several ranks (rank_exchange.hpp)
  double motion_limit_ = 0.0;         // m per step a particle may move (several ranks)
  double reach_ = 0.0;                // interaction radius m (several ranks)
  // Several ranks: this step's owned particles, first-pass list (owned and the halo near the
  // part), the rest of the halo, and the two groups of an overlapped second pass.
  std::vector<std::uint32_t> owned_, first_pass_, far_halo_, near_cut_, inside_, inside_members_;
  bool exchanged_ahead_ = false;  // the last step's end made this step's exchange
  bool checked_ = false;          // this step's checks are done
  std::vector<std::uint8_t> cell_has_fluid_;
  std::vector<float> pressure_term_;  // P / rho^2 per particle, for the momentum equation
  std::vector<Vector3f> acceleration_;
  std::vector<float> density_rate_;
  std::vector<Vector3f> shift_velocity_;  // particle shifting: s_a of the last pass (m/s)
  std::vector<Vector3d> start_position_;
  std::vector<Vector3f> start_velocity_;
  std::vector<float> start_density_;
  std::vector<std::uint32_t> cell_of_particle_;
  std::vector<std::uint32_t> sorted_cell_;  // cell of each particle after the sort
  CellLocalPositions local_positions_;      // float copy for the candidate pre-filter
  std::vector<std::uint32_t> permutation_;
  std::vector<std::uint32_t> cell_begin_;
  std::vector<std::uint32_t> scratch_u32_;
  std::vector<std::uint8_t> scratch_u8_;
  std::vector<Vector3d> scratch_vector3d_;
  std::vector<Vector3f> scratch_vector3f_;
  std::vector<float> scratch_float_;
};

}  // namespace

std::unique_ptr<Backend> make_openmp_backend(const SolverSettings& settings) {
  return std::make_unique<OpenmpBackend>(settings);
}

}  // namespace scree
