// The CUDA backend (see cuda_backend.hpp). One step, as in the OpenMP backend:
//   1. sort by cell: keys = cell index (flagged particles last), CUB radix sort over the bits the
//      cell count needs, cell table from the sorted keys, gather every array into cell order;
//   2. rates at the start state (compute_fluid_rates) and the dt maxima (CUB block reduction);
//   3. dt on the host (stable_time_step, bounded_time_step);
//   4. symplectic: predictor, then the half-step rates fused with the corrector and the particle
//      checks; Verlet: the update fused with the checks;
//   5. the step's counters read back; lost particles and NaN reported as the CPU backend does.
// Particle shifting (Shifting nobound or full) needs no memory of its own: the symplectic
// corrector kernel computes and applies the shift in its pass; for Verlet the rates pass writes
// the shift velocities into the second position buffer, free between the sort and the update.
// TensileCorrection > 0 switches the template flag kTensile of both interaction kernels
// (Monaghan's artificial stress, tensile_correction.hpp); no memory of its own either.
// Memory per particle (symplectic): two state buffers of double3 position + float4 velocity/
// density (80 B; the second one is the sort target, the rates buffer and the half step in turn),
// kind and id (8 B), four 32-bit sort arrays (16 B; two of them are the kind/id sort targets),
// one status byte: 105 B, plus 16 B for Verlet's previous velocity/density.
// Moving rigid bodies (cuda_rigid_bodies.cuh) add their own arrays, allocated by load_bodies:
// 304 B per body particle (offset, slot, fluid and contact force, contact and near weights, two
// sets of 8 contact springs) and 692 B per body; their step follows OpenmpBackend::step_symplectic
// (advance_with_bodies below).
// On several ranks (join_ranks; rank_staging.cuh) each step opens with the exchange of migrants
// and halo through pinned host memory; the arrays then hold this rank's particles and its halo,
// with room to spare (kRankHeadroom), and a halo mask (2 B per particle with its sort target).
#include <cuda_runtime.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cub/device/device_radix_sort.cuh>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "solver/backend/cuda/cuda_backend.hpp"
#include "solver/backend/cuda/cuda_check.hpp"
#include "solver/backend/cuda/cuda_memory.cuh"
#include "solver/backend/cuda/cuda_rigid_bodies.cuh"
#include "solver/backend/cuda/device_buffer.hpp"
#include "solver/backend/cuda/phase_timer.hpp"
#include "solver/backend/cuda/rank_staging.cuh"
#include "solver/backend/cuda/step_checks.cuh"
#include "solver/backend/cuda/step_kernels.cuh"
#include "solver/backend/cuda/substep_graph.cuh"
#include "solver/backend/rank_exchange.hpp"
#include "solver/backend/time_step_choice.hpp"
#include "solver/integrators/time_step.hpp"
#include "solver/physics/kernels/cubic_spline.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"

namespace scree {

namespace {

using cuda::device_name;
using cuda::DeviceBuffer;
using cuda::gibibytes;
using cuda::key_bits;
using cuda::kStateBytes;
using cuda::per_particle_bytes;
using cuda::sort_scratch_bytes;

// On several ranks: the halo mask and its sort target.
constexpr std::size_t kRankBytes = 2 * sizeof(std::uint8_t);
// On several ranks the arrays leave room for the halo and the migrants of the coming steps: a
// part of n particles gets n * kRankHeadroom + kRankSpareParticles entries (grown when short).
constexpr double kRankHeadroom = 1.25;
constexpr std::size_t kRankSpareParticles = 4096;

class CudaBackend final : public Backend {
 public:
  explicit CudaBackend(const SolverSettings& settings)
      : settings_(settings), limits_(make_particle_limits(settings)) {
    if (cuda_device_count() == 0) {
      throw std::runtime_error(
          "--backend gpu: no usable CUDA device (cudaGetDeviceCount found "
          "none); use --backend cpu");
    }
    const char* timing_file = std::getenv("SCREE_CUDA_PHASE_TIMES");
    if (timing_file && *timing_file) timer_.enable(timing_file);
  }

  std::string name() const override { return "cuda (" + device_name() + ")"; }

  void load(const ParticleState& state) override {
    const std::size_t count = state.size();
    if (count > std::numeric_limits<std::int32_t>::max()) {
      throw std::invalid_argument("the CUDA backend takes at most 2^31-1 particles, got " +
                                  std::to_string(count));
    }
    allocate(exchange_ ? static_cast<std::size_t>(kRankHeadroom * static_cast<double>(count)) +
                             kRankSpareParticles
                       : count);
    count_ = static_cast<std::uint32_t>(count);
    halo_count_ = 0;
    exchanged_ahead_ = false;
    if (exchange_) SCREE_CUDA_CHECK(cudaMemset(halo_.data(), 0, halo_.bytes()));
    if (count == 0) return;
    std::vector<float4> packed(count);
    for (std::size_t i = 0; i < count; ++i) {
      packed[i] = make_float4(state.velocity[i].x, state.velocity[i].y, state.velocity[i].z,
                              state.density[i]);
    }
    upload(position_.data(), state.position.data(), count);
    upload(velocity_density_.data(), packed.data(), count);
    upload(kind_.data(), state.kind.data(), count);
    upload(id_.data(), state.id.data(), count);
    if (verlet()) {
      const bool has_previous = !state.previous_velocity.empty();
      for (std::size_t i = 0; i < count; ++i) {
        const Vector3f& v = has_previous ? state.previous_velocity[i] : state.velocity[i];
        const float rho = has_previous ? state.previous_density[i] : state.density[i];
        packed[i] = make_float4(v.x, v.y, v.z, rho);
      }
      upload(previous_.data(), packed.data(), count);
    }
    SCREE_CUDA_CHECK(cudaMemset(flags_.data(), 0, count));
  }

  // Moving bodies (RigidAlgorithm sph or dem) live on the device from here on; held in place
  // (fixed) they are walls.
  void load_bodies(const bodies::BodySystem& system) override {
    if (system.body_count() > 0 && system.algorithm != bodies::RigidAlgorithm::fixed &&
        settings_.step_algorithm != StepAlgorithm::symplectic) {
      throw std::runtime_error(
          "moving rigid bodies need StepAlgorithm=\"symplectic\" (their Newton-Euler update "
          "follows its predictor and corrector); change StepAlgorithm or set "
          "RigidAlgorithm=\"fixed\"");
    }
    bodies_.load(system, settings_.grid.period);
  }

  // One GPU per rank: the host's ranks take its devices in turn.
  void join_ranks(RankExchange& exchange, double reach) override {
    exchange_ = &exchange;
    reach_ = reach;
    motion_limit_ = 0.125 * reach;  // as OpenmpBackend::join_ranks
    const int device = exchange.host_rank() % cuda_device_count();
    SCREE_CUDA_CHECK(cudaSetDevice(device));
    bodies_.join_ranks(exchange);
  }
  // On several ranks every rank moves every body alike; the springs come from their owners.
  void store_bodies(bodies::BodySystem& system) const override {
    if (bodies_.body_count() == 0) return;
    bodies_.store(system);
    if (exchange_) exchange_->gather_springs(system.contacts, bodies_.owned_members());
  }

  void store(ParticleState& state) const override {
    store_part(state);
    if (exchange_) exchange_->gather_particles(state);
  }

  void store_part(ParticleState& state) const override {
    const std::size_t count = count_;
    state.resize(count, verlet());
    if (count == 0) return;
    std::vector<float4> packed(count);
    download(state.position.data(), position_.data(), count);
    download(packed.data(), velocity_density_.data(), count);
    download(state.kind.data(), kind_.data(), count);
    download(state.id.data(), id_.data(), count);
    for (std::size_t i = 0; i < count; ++i) {
      state.velocity[i] = {packed[i].x, packed[i].y, packed[i].z};
      state.density[i] = packed[i].w;
    }
    if (verlet()) {
      download(packed.data(), previous_.data(), count);
      for (std::size_t i = 0; i < count; ++i) {
        state.previous_velocity[i] = {packed[i].x, packed[i].y, packed[i].z};
        state.previous_density[i] = packed[i].w;
      }
    }
    // Without the particles flagged by the last step's checks (they leave at the next sort),
    // as the OpenMP backend stores them.
    std::vector<std::uint8_t> flags(count);
    download(flags.data(), flags_.data(), count);
    if (exchange_) {  // and without the halo
      std::vector<std::uint8_t> halo(count);
      download(halo.data(), halo_.data(), count);
      for (std::size_t i = 0; i < count; ++i) flags[i] |= halo[i];
    }
    state = without_flagged(state, flags);
  }

  // The particles this rank advances for the run (its halo aside).
  std::size_t particle_count() const override { return count_ - halo_count_; }

  double bytes_per_particle() const override {
    return capacity_ > 0 ? static_cast<double>(allocated_bytes_ + bodies_.allocated_bytes()) /
                               static_cast<double>(capacity_)
                         : 0.0;
  }

  StepReport step(double time, std::uint64_t step_index) override {
    StepReport report;
    timer_.begin_step();
    if (exchange_) exchange_with_ranks();
    sort_by_cell();
    FluidModel model = settings_.model;
    model.gravity = gravity_at(settings_, time);
    model.density_diffusion.gravity = model.gravity;
    if (model.tensile_correction.epsilon > 0.0f) {
      advance_with_kernel<true>(model, time, step_index, report);
    } else {
      advance_with_kernel<false>(model, time, step_index, report);
    }
    report_checks(time + report.time_step, report);
    if (exchange_) exchange_->combine_report(report);
    timer_.mark("report");
    timer_.end_step();
    return report;
  }

 private:
  bool verlet() const { return settings_.step_algorithm == StepAlgorithm::verlet; }

  template <class T>
  static void upload(T* device, const T* host, std::size_t count) {
    SCREE_CUDA_CHECK(cudaMemcpy(device, host, count * sizeof(T), cudaMemcpyHostToDevice));
  }
  template <class T>
  static void download(T* host, const T* device, std::size_t count) {
    SCREE_CUDA_CHECK(cudaMemcpy(host, device, count * sizeof(T), cudaMemcpyDeviceToHost));
  }

  // Room for `count` particles (throws CudaOutOfMemoryError when short).
  void allocate(std::size_t count) {
    const std::size_t extra = exchange_ ? kRankBytes : 0;
    const CudaMemoryPlan plan = plan_cuda_memory(count, settings_, extra);  // throws when short
    release_all();
    try {
      position_.allocate(count, &allocated_bytes_);
      other_position_.allocate(count, &allocated_bytes_);
      velocity_density_.allocate(count, &allocated_bytes_);
      other_velocity_density_.allocate(count, &allocated_bytes_);
      kind_.allocate(count, &allocated_bytes_);
      id_.allocate(count, &allocated_bytes_);
      for (auto& scratch : scratch_) scratch.allocate(count, &allocated_bytes_);
      flags_.allocate(count, &allocated_bytes_);
      if (verlet()) previous_.allocate(count, &allocated_bytes_);
      cell_begin_.allocate(settings_.grid.cell_count() + 1, &allocated_bytes_);
      sort_scratch_.allocate(
          std::max<std::size_t>(sort_scratch_bytes(count, settings_.grid.cell_count()), 1),
          &allocated_bytes_);
      counters_.allocate(1, &allocated_bytes_);
      listed_count_.allocate(1, &allocated_bytes_);
      if (exchange_) {
        halo_.allocate(count, &allocated_bytes_);
        other_halo_.allocate(count, &allocated_bytes_);
        select_scratch_.allocate(std::max<std::size_t>(staging_.select_scratch_bytes(count), 1),
                                 &allocated_bytes_);
      }
    } catch (const std::runtime_error& error) {
      release_all();
      throw CudaOutOfMemoryError("GPU memory: allocating " + gibibytes(plan.total_bytes) + " for " +
                                     std::to_string(count) + " particles failed although " +
                                     gibibytes(plan.free_bytes) + " were reported free (" +
                                     error.what() + "); run fewer particles",
                                 0);
    }
    capacity_ = count;
  }

  void release_all() {
    for (auto* buffer : {&position_, &other_position_}) buffer->release();
    for (auto* buffer : {&velocity_density_, &other_velocity_density_, &previous_})
      buffer->release();
    for (auto* buffer : {&kind_, &id_, &cell_begin_, &listed_count_}) buffer->release();
    for (auto& scratch : scratch_) scratch.release();
    flags_.release();
    sort_scratch_.release();
    counters_.release();
    for (auto* buffer : {&halo_, &other_halo_, &select_scratch_}) buffer->release();
    capacity_ = 0;
  }

  // On several ranks: room for `needed` particles, keeping the first count_ of each array (the
  // scratch arrays hold nothing between the exchange and the sort).
  void reserve(std::size_t needed) {
    if (needed <= capacity_) return;
    const std::size_t capacity =
        static_cast<std::size_t>(kRankHeadroom * static_cast<double>(needed));
    if (capacity > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
      throw std::runtime_error("rank " + std::to_string(exchange_->rank()) + " would hold " +
                               std::to_string(needed) +
                               " particles, more than the CUDA backend takes; run on more ranks");
    }
    // Only what grows must fit beside what is held.
    const std::size_t per_particle = per_particle_bytes(settings_) + kRankBytes;
    std::size_t free_bytes = 0, total_bytes = 0;
    SCREE_CUDA_CHECK(cudaMemGetInfo(&free_bytes, &total_bytes));
    const std::size_t more = (capacity - capacity_) * per_particle +
                             sort_scratch_bytes(capacity, settings_.grid.cell_count());
    if (more + total_bytes / 50 > free_bytes) {
      throw CudaOutOfMemoryError("GPU out of memory: rank " + std::to_string(exchange_->rank()) +
                                     "'s part and halo grew to " + std::to_string(needed) +
                                     " particles; growing its arrays needs " + gibibytes(more) +
                                     " more but " + device_name() + " has " +
                                     gibibytes(free_bytes) +
                                     " free; run on more GPUs or coarsen dp",
                                 capacity_);
    }
    auto regrow = [&](auto& buffer, std::size_t keep) {
      std::remove_reference_t<decltype(buffer)> bigger;
      bigger.allocate(capacity, &allocated_bytes_);
      if (keep > 0) {
        SCREE_CUDA_CHECK(cudaMemcpy(bigger.data(), buffer.data(), keep * sizeof(*buffer.data()),
                                    cudaMemcpyDeviceToDevice));
      }
      buffer.swap(bigger);
    };
    for (auto* buffer : {&position_, &other_position_})
      regrow(*buffer, buffer == &position_ ? count_ : 0);
    for (auto* buffer : {&velocity_density_, &other_velocity_density_})
      regrow(*buffer, buffer == &velocity_density_ ? count_ : 0);
    if (verlet()) regrow(previous_, count_);
    for (auto* buffer : {&kind_, &id_}) regrow(*buffer, count_);
    for (auto& scratch : scratch_) regrow(scratch, 0);
    for (auto* buffer : {&flags_, &halo_}) regrow(*buffer, count_);
    regrow(other_halo_, 0);
    sort_scratch_.allocate(
        std::max<std::size_t>(sort_scratch_bytes(capacity, settings_.grid.cell_count()), 1),
        &allocated_bytes_);
    select_scratch_.allocate(std::max<std::size_t>(staging_.select_scratch_bytes(capacity), 1),
                             &allocated_bytes_);
    capacity_ = capacity;
  }

  cuda::StagedArrays staged_arrays() {
    return {position_.data(),
            velocity_density_.data(),
            kind_.data(),
            id_.data(),
            verlet() ? previous_.data() : nullptr,
            flags_.data(),
            halo_.data()};
  }

  // Before the sort on several ranks (rank_staging.cuh): the particles outside the exchange's
  // interior to the host, the exchange, its result behind the particles that stay. After an
  // overlapped step (corrector_overlapped) the exchange is done: its result is uploaded.
  void exchange_with_ranks() {
    const cuda::StagingScratch scratch{other_position_.data(), other_velocity_density_.data(),
                                       scratch_[1].data(),     scratch_[3].data(),
                                       scratch_[2].data(),     scratch_[0].data(),
                                       other_halo_.data(),     listed_count_.data()};
    ExchangeInterior interior;
    ParticleState moving;
    std::vector<std::uint8_t> halo;
    if (exchanged_ahead_) {
      interior = ahead_interior_;
      staging_.mark_outgoing(staged_arrays(), count_, interior, scratch);
      std::swap(moving, ahead_incoming_);
      halo.swap(ahead_halo_);
      exchanged_ahead_ = false;
    } else {
      interior = exchange_->interior();
      staging_.download_listed(staged_arrays(), count_, interior, scratch, select_scratch_.data(),
                               select_scratch_.size(), moving);
      timer_.mark("exchange-download");
      halo.assign(moving.size(), 0);
      const std::vector<std::uint8_t> drop(moving.size(), 0);
      // The springs of the body particles handed over travel with them (moving bodies do not
      // overlap the exchange, so this is the only path they take).
      const MemberSprings springs = bodies_.springs_for_exchange(moving);
      exchange_->exchange(moving, halo, drop, springs);
      bodies_.springs_after_exchange(moving, halo);
      timer_.mark("exchange-mpi");
    }
    // The halo copies beyond reach of the part skip the start pass (OpenmpBackend's far halo):
    // the particles do not move between here and that pass.
    const double first_pass_width = reach_ + 2.0 * motion_limit_;
    for (std::size_t k = 0; k < halo.size(); ++k) {
      if (halo[k] != cuda::kOwned && !exchange_->near_part(moving.position[k], first_pass_width))
        halo[k] = cuda::kHaloBeyondReach;
    }
    // With `everything` the device kept nothing.
    const std::uint32_t offset = interior.everything ? 0 : count_;
    if (interior.everything) count_ = 0;
    reserve(std::size_t{offset} + moving.size());
    staging_.upload(moving, halo, offset, staged_arrays());  // (the arrays may have grown)
    count_ = offset + static_cast<std::uint32_t>(moving.size());
    halo_count_ = static_cast<std::uint32_t>(
        std::count_if(halo.begin(), halo.end(), [](std::uint8_t h) { return h != cuda::kOwned; }));
    timer_.mark("exchange-upload");
  }

  // On several ranks: every rank's bounds, so that all take the same step.
  TimeStepInputs combined(const cuda::StepCounters& maxima) const {
    double bounds[2] = {maxima.maximum_force, maxima.maximum_viscous_rate};
    if (exchange_) exchange_->maximum(bounds, 2);
    return {bounds[0], bounds[1]};
  }

  // On several ranks: stops the run when a particle would move further in this step than the
  // halo allows for (OpenmpBackend::check_motion_within_halo).
  void check_motion_within_halo(double dt) {
    if (!exchange_) return;
    double fastest = staging_.maximum_owned_speed(velocity_density_.data(), halo_.data(), count_);
    exchange_->maximum(&fastest, 1);
    require_motion_within_halo(fastest, dt, motion_limit_);
  }

  void sort_by_cell() {
    const std::uint32_t cell_count = settings_.grid.cell_count();
    std::uint32_t kept = 0;
    std::uint32_t* order = nullptr;
    if (count_ > 0) {
      cuda::cell_keys_kernel<<<cuda::block_count(count_), cuda::kBlockSize>>>(
          settings_.grid, position_.data(), flags_.data(), count_, scratch_[0].data(),
          scratch_[2].data());
      SCREE_CUDA_CHECK_LAUNCH("cell_keys_kernel");
      cub::DoubleBuffer<std::uint32_t> keys(scratch_[0].data(), scratch_[1].data());
      cub::DoubleBuffer<std::uint32_t> values(scratch_[2].data(), scratch_[3].data());
      std::size_t scratch_bytes = sort_scratch_.size();
      SCREE_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(sort_scratch_.data(), scratch_bytes, keys,
                                                       values, static_cast<int>(count_), 0,
                                                       key_bits(cell_count)));
      cuda::cell_ranges_kernel<<<cuda::block_count(count_), cuda::kBlockSize>>>(
          keys.Current(), count_, cell_begin_.data());
      SCREE_CUDA_CHECK_LAUNCH("cell_ranges_kernel");
      cuda::cell_range_ends_kernel<<<cuda::block_count(cell_count + 1), cuda::kBlockSize>>>(
          keys.Current(), count_, cell_count, cell_begin_.data());
      SCREE_CUDA_CHECK_LAUNCH("cell_range_ends_kernel");
      download(&kept, cell_begin_.data() + cell_count, 1);
      order = values.Current();
    } else {
      SCREE_CUDA_CHECK(cudaMemset(cell_begin_.data(), 0, cell_begin_.bytes()));
      if (bodies_.moving()) bodies_.index_members(kind_.data(), id_.data(), 0, halo_or_null());
      return;
    }
    timer_.mark("sort");
    // Both key arrays are free now: they receive kind and id in cell order.
    const int order_index = order == scratch_[2].data() ? 2 : 3;
    if (kept > 0) {
      cuda::reorder_kernel<<<cuda::block_count(kept), cuda::kBlockSize>>>(
          order, kept, position_.data(), velocity_density_.data(), kind_.data(), id_.data(),
          other_position_.data(), other_velocity_density_.data(), scratch_[0].data(),
          scratch_[1].data());
      SCREE_CUDA_CHECK_LAUNCH("reorder_kernel");
    }
    position_.swap(other_position_);
    velocity_density_.swap(other_velocity_density_);
    kind_.swap(scratch_[0]);
    id_.swap(scratch_[1]);
    if (verlet() && kept > 0) {
      cuda::reorder_float4_kernel<<<cuda::block_count(kept), cuda::kBlockSize>>>(
          scratch_[order_index].data(), kept, previous_.data(), other_velocity_density_.data());
      SCREE_CUDA_CHECK_LAUNCH("reorder_float4_kernel");
      previous_.swap(other_velocity_density_);
    }
    if (exchange_ && kept > 0) {
      cuda::reorder_bytes_kernel<<<cuda::block_count(kept), cuda::kBlockSize>>>(
          scratch_[order_index].data(), kept, halo_.data(), other_halo_.data());
      SCREE_CUDA_CHECK_LAUNCH("reorder_bytes_kernel");
      halo_.swap(other_halo_);
    }
    count_ = kept;
    if (kept > 0) SCREE_CUDA_CHECK(cudaMemsetAsync(flags_.data(), 0, kept));
    if (bodies_.moving()) bodies_.index_members(kind_.data(), id_.data(), count_, halo_or_null());
    timer_.mark("reorder");
  }

  const std::uint8_t* halo_or_null() const { return exchange_ ? halo_.data() : nullptr; }

  cuda::DeviceParticleView view(const DeviceBuffer<Vector3d>& positions,
                                const DeviceBuffer<float4>& velocity_density) const {
    return {positions.data(), velocity_density.data(), kind_.data(), id_.data(), halo_or_null()};
  }

  // The view of an interaction pass: with the pass's P / rho^2 per particle, computed now into
  // the fourth sort array (free from the reorder to the next exchange; corrector_overlapped's
  // staging uses the other three).
  cuda::DeviceParticleView fluid_view(const DeviceBuffer<Vector3d>& positions,
                                      const DeviceBuffer<float4>& velocity_density) {
    cuda::DeviceParticleView particles = view(positions, velocity_density);
    float* pressure_terms = reinterpret_cast<float*>(scratch_[3].data());
    if (count_ > 0) {
      cuda::pressure_terms_kernel<<<cuda::block_count(count_), cuda::kBlockSize>>>(
          velocity_density.data(), count_, settings_.model.equation_of_state, pressure_terms);
      SCREE_CUDA_CHECK_LAUNCH("pressure_terms_kernel");
    }
    particles.pressure_terms = pressure_terms;
    return particles;
  }

  // The step with the case's kernel; kTensile: Monaghan's artificial stress in every pass
  // (TensileCorrection > 0, tensile_correction.hpp).
  template <bool kTensile>
  void advance_with_kernel(const FluidModel& model, double time, std::uint64_t step_index,
                           StepReport& report) {
    const auto h = static_cast<float>(settings_.smoothing_length);
    if (bodies_.moving()) {
      if (settings_.kernel == KernelType::wendland_c2) {
        advance_with_bodies<kTensile>(model, WendlandC2Kernel::make(h, settings_.dimensions), time,
                                      report);
      } else {
        advance_with_bodies<kTensile>(model, CubicSplineKernel::make(h, settings_.dimensions), time,
                                      report);
      }
    } else if (settings_.kernel == KernelType::wendland_c2) {
      advance<kTensile>(model, WendlandC2Kernel::make(h, settings_.dimensions), time, step_index,
                        report);
    } else {
      advance<kTensile>(model, CubicSplineKernel::make(h, settings_.dimensions), time, step_index,
                        report);
    }
  }

  template <bool kTensile, class Kernel>
  void advance(const FluidModel& model, const Kernel& kernel, double time, std::uint64_t step_index,
               StepReport& report) {
    const cuda::StepCounters initial = cuda::initial_step_counters(count_);
    SCREE_CUDA_CHECK(
        cudaMemcpyAsync(counters_.data(), &initial, sizeof(initial), cudaMemcpyHostToDevice));
    if (count_ == 0) {  // (a rank may hold none for a while: it still takes part in the step)
      choose_time_step(settings_, combined({}), time, report);
      check_motion_within_halo(report.time_step);
      if (can_overlap_exchange()) {  // the others make the next exchange now: so does this one
        const ExchangeInterior interior = exchange_->interior();
        exchange_->begin_exchange({}, {}, {}, {});
        exchange_->finish_exchange(ahead_incoming_, ahead_halo_);
        ahead_interior_ = interior;
        exchanged_ahead_ = true;
      }
      return;
    }
    const CellNeighbourWalker walker{settings_.grid, cell_begin_.data()};
    const unsigned int blocks = cuda::block_count(count_);
    const bool shifting = model.shifting.mode != ShiftingMode::none;
    // Rates of the start state into the second state buffer (free until the predictor); with
    // Verlet and shifting, the shift velocities into the second position buffer.
    if (shifting && verlet()) {
      cuda::rates_kernel<Kernel, true, kTensile><<<blocks, cuda::kBlockSize>>>(
          fluid_view(position_, velocity_density_), walker, model, kernel, count_,
          other_velocity_density_.data(), counters_.data(), other_position_.data());
    } else {
      cuda::rates_kernel<Kernel, false, kTensile><<<blocks, cuda::kBlockSize>>>(
          fluid_view(position_, velocity_density_), walker, model, kernel, count_,
          other_velocity_density_.data(), counters_.data());
    }
    SCREE_CUDA_CHECK_LAUNCH("rates_kernel");
    cuda::StepCounters maxima{};
    download(&maxima, counters_.data(), 1);
    timer_.mark("rates");
    const double dt = choose_time_step(settings_, combined(maxima), time, report);
    check_motion_within_halo(dt);
    const float rho0 = model.equation_of_state.reference_density;
    if (!verlet()) {
      cuda::symplectic_predictor_kernel<<<blocks, cuda::kBlockSize>>>(
          position_.data(), velocity_density_.data(), kind_.data(), count_, dt, rho0,
          other_position_.data(), other_velocity_density_.data());
      SCREE_CUDA_CHECK_LAUNCH("symplectic_predictor_kernel");
      timer_.mark("predictor");
      if (can_overlap_exchange()) {
        corrector_overlapped<kTensile>(model, kernel, walker, dt);
      } else {
        launch_corrector<kTensile>(model, kernel, walker, dt, {});
        timer_.mark("rates+corrector");
      }
    } else {
      const bool decoupling =
          (step_index + 1) % static_cast<std::uint64_t>(settings_.verlet_steps) == 0;
      if (shifting) {
        cuda::verlet_kernel<true><<<blocks, cuda::kBlockSize>>>(
            other_velocity_density_.data(), kind_.data(), count_, dt, decoupling, rho0, limits_,
            position_.data(), velocity_density_.data(), previous_.data(), flags_.data(),
            counters_.data(), model.shifting, other_position_.data(), halo_or_null());
      } else {
        cuda::verlet_kernel<<<blocks, cuda::kBlockSize>>>(
            other_velocity_density_.data(), kind_.data(), count_, dt, decoupling, rho0, limits_,
            position_.data(), velocity_density_.data(), previous_.data(), flags_.data(),
            counters_.data(), {}, nullptr, halo_or_null());
      }
      SCREE_CUDA_CHECK_LAUNCH("verlet_kernel");
      timer_.mark("verlet");
    }
  }

  // The half-step pass fused with the corrector (without moving bodies) over `pass`.
  template <bool kTensile, class Kernel>
  void launch_corrector(const FluidModel& model, const Kernel& kernel,
                        const CellNeighbourWalker& walker, double dt, cuda::PassGroup pass) {
    const unsigned int blocks = cuda::block_count(count_);
    if (model.shifting.mode != ShiftingMode::none) {
      cuda::corrector_kernel<Kernel, false, true, kTensile><<<blocks, cuda::kBlockSize>>>(
          fluid_view(other_position_, other_velocity_density_), walker, model, kernel, count_, dt,
          limits_, position_.data(), velocity_density_.data(), flags_.data(), counters_.data(), {},
          pass);
    } else {
      cuda::corrector_kernel<Kernel, false, false, kTensile><<<blocks, cuda::kBlockSize>>>(
          fluid_view(other_position_, other_velocity_density_), walker, model, kernel, count_, dt,
          limits_, position_.data(), velocity_density_.data(), flags_.data(), counters_.data(), {},
          pass);
    }
    SCREE_CUDA_CHECK_LAUNCH("corrector_kernel");
  }

  // Whether this step's half-step pass may overlap the next exchange (as
  // OpenmpBackend::can_overlap_exchange): several ranks, the symplectic scheme, no moving bodies,
  // and not the exchange that may cut the slabs again (it must see every particle).
  bool can_overlap_exchange() const {
    return exchange_ && !verlet() && !bodies_.moving() && !exchange_->interior().everything;
  }

  // The half-step pass in two groups with the next step's exchange between them (as
  // OpenmpBackend::second_half_overlapped; docs/distributed.md, "Overlap"): the owned particles
  // that start the step within 2 motion_limit_ of the interior's boundaries, or outside it, go
  // first; those of them that leave the interior are downloaded and handed to begin_exchange; the
  // GPU then computes the rest (they end the step inside the interior, which the exchange leaves
  // alone) while the host lets the messages advance. The next step's exchange_with_ranks only
  // uploads the result.
  template <bool kTensile, class Kernel>
  void corrector_overlapped(const FluidModel& model, const Kernel& kernel,
                            const CellNeighbourWalker& walker, double dt) {
    const ExchangeInterior interior = exchange_->interior();
    const double margin = 2.0 * motion_limit_;
    // Free during the step: the halo's sort target (groups) and the sort arrays (selection).
    std::uint8_t* group = other_halo_.data();
    const cuda::StagingScratch scratch{nullptr,
                                       nullptr,
                                       nullptr,
                                       nullptr,
                                       scratch_[0].data(),
                                       scratch_[1].data(),
                                       reinterpret_cast<std::uint8_t*>(scratch_[2].data()),
                                       listed_count_.data()};
    cuda::mark_groups_kernel<<<cuda::block_count(count_), cuda::kBlockSize>>>(
        position_.data(), halo_.data(), count_, interior, margin, group);
    SCREE_CUDA_CHECK_LAUNCH("mark_groups_kernel");
    launch_corrector<kTensile>(model, kernel, walker, dt, {group, cuda::kNearCutGroup});
    timer_.mark("rates+corrector near cuts");
    ParticleState leaving;
    staging_.download_leaving_group(staged_arrays(), count_, interior, group, scratch,
                                    select_scratch_.data(), select_scratch_.size(), leaving);
    const std::vector<std::uint8_t> none(leaving.size(), 0);
    exchange_->begin_exchange(leaving, none, none, {});
    timer_.mark("exchange-download");
    launch_corrector<kTensile>(model, kernel, walker, dt, {group, cuda::kInsideGroup});
    for (;;) {
      const cudaError_t state = cudaStreamQuery(nullptr);
      if (state == cudaSuccess) break;
      if (state != cudaErrorNotReady) SCREE_CUDA_CHECK(state);
      exchange_->progress_exchange();
    }
    timer_.mark("rates+corrector");
    const std::uint32_t escaped =
        staging_.count_escaped(staged_arrays(), count_, interior, group, listed_count_.data());
    exchange_->finish_exchange(ahead_incoming_, ahead_halo_);
    timer_.mark("exchange-mpi");
    if (escaped > 0) {
      throw std::runtime_error(
          "a particle moved more than " + std::to_string(margin) +
          " m in one step, further than the exchange between ranks allows for; lower "
          "CFLnumber or run on one rank");
    }
    ahead_interior_ = interior;
    exchanged_ahead_ = true;
  }

  // The symplectic step with moving bodies, as OpenmpBackend::step_symplectic: rates and (with
  // contacts) the DEM at the start, dt (the contact bound joins it directly or through the
  // number of DEM sub-steps), body loads, predictor for the particles and half state for the
  // bodies (their particles placed there), the half-step pass fused with the corrector (body
  // particles leave their fluid force), with one sub-step the DEM there and the full body step;
  // otherwise the sub-steps, each a half state, a DEM pass, a commit of the springs and a full
  // step with the fluid's load held at its half-step value. Last the body particles are placed
  // at the end state and checked. On several ranks the time-step bounds and the per-body sums
  // are combined over the ranks, and a rank that holds no particle for a while still takes part
  // in every sum (its particle kernels are skipped).
  template <bool kTensile, class Kernel>
  void advance_with_bodies(const FluidModel& model, const Kernel& kernel, double time,
                           StepReport& report) {
    using Pose = cuda::CudaRigidBodies::Pose;
    const cuda::StepCounters initial = cuda::initial_step_counters(count_);
    SCREE_CUDA_CHECK(
        cudaMemcpyAsync(counters_.data(), &initial, sizeof(initial), cudaMemcpyHostToDevice));
    if (count_ == 0 && !exchange_) {
      choose_time_step(settings_, {}, time, report);
      return;
    }
    const CellNeighbourWalker walker{settings_.grid, cell_begin_.data()};
    const bool particles = count_ > 0;
    const unsigned int blocks = cuda::block_count(count_);
    const bool contacts = bodies_.contacts();
    const float body_particle_mass = model.boundary_particle_mass;
    const Vector3d gravity = to_double(model.gravity);
    if (particles) {
      cuda::rates_kernel<Kernel, false, kTensile><<<blocks, cuda::kBlockSize>>>(
          fluid_view(position_, velocity_density_), walker, model, kernel, count_,
          other_velocity_density_.data(), counters_.data());
      SCREE_CUDA_CHECK_LAUNCH("rates_kernel");
    }
    bodies_.start_pass(view(position_, velocity_density_), walker, other_velocity_density_.data(),
                       body_particle_mass, counters_.data());
    cuda::StepCounters maxima{};
    download(&maxima, counters_.data(), 1);
    bodies_.fit_candidates(maxima.contact_candidates, view(position_, velocity_density_), walker,
                           counters_.data());
    timer_.mark("rates");
    double dt = choose_time_step(settings_, combined(maxima), time, report);
    int substeps = 1;
    if (contacts) {
      double contact_time_step = maxima.minimum_contact_time_step;
      if (exchange_) exchange_->minimum(&contact_time_step, 1);
      const double limited =
          dem_substep_plan(dt, contact_time_step, bodies_.substeps_max(), substeps);
      if (limited != dt) report.time_step = limited;
      dt = limited;
    }
    check_motion_within_halo(dt);
    bodies_.sum_loads(Pose::start, true, contacts);
    const float rho0 = model.equation_of_state.reference_density;
    if (particles) {
      cuda::symplectic_predictor_kernel<<<blocks, cuda::kBlockSize>>>(
          position_.data(), velocity_density_.data(), kind_.data(), count_, dt, rho0,
          other_position_.data(), other_velocity_density_.data());
      SCREE_CUDA_CHECK_LAUNCH("symplectic_predictor_kernel");
    }
    bodies_.half_state(Pose::start, Pose::half, gravity, dt);
    bodies_.place(Pose::half, kind_.data(), limits_, false, other_position_.data(),
                  other_velocity_density_.data(), flags_.data(), counters_.data());
    timer_.mark("predictor");
    if (particles && model.shifting.mode != ShiftingMode::none) {
      cuda::corrector_kernel<Kernel, true, true, kTensile><<<blocks, cuda::kBlockSize>>>(
          fluid_view(other_position_, other_velocity_density_), walker, model, kernel, count_, dt,
          limits_, position_.data(), velocity_density_.data(), flags_.data(), counters_.data(),
          bodies_.coupling(body_particle_mass));
      SCREE_CUDA_CHECK_LAUNCH("corrector_kernel");
    } else if (particles) {
      cuda::corrector_kernel<Kernel, true, false, kTensile><<<blocks, cuda::kBlockSize>>>(
          fluid_view(other_position_, other_velocity_density_), walker, model, kernel, count_, dt,
          limits_, position_.data(), velocity_density_.data(), flags_.data(), counters_.data(),
          bodies_.coupling(body_particle_mass));
      SCREE_CUDA_CHECK_LAUNCH("corrector_kernel");
    }
    // The half state's count pass (as the CPU's compute_rates opens with it); with one sub-step
    // its contacts are the step's (the DEM reads the half state, which the corrector left
    // untouched).
    if (contacts && substeps == 1) {
      bodies_.contact_pass(view(other_position_, other_velocity_density_), walker,
                           static_cast<float>(0.5 * dt), static_cast<float>(dt), counters_.data());
    } else if (contacts) {
      bodies_.count_pass(view(other_position_, other_velocity_density_), walker);
    }
    bodies_.sum_loads(Pose::half, true, contacts && substeps == 1);
    timer_.mark("rates+corrector");
    if (substeps == 1) {
      if (contacts) bodies_.commit_history();
      bodies_.full_step(Pose::start, Pose::half, Pose::end, gravity, dt, true, limits_);
    } else {
      // The DEM sub-steps, on the end-state buffers (the DEM sees only walls and bodies).
      const double substep = dt / substeps;
      bodies_.copy_states(Pose::start, Pose::substep);
      const auto dem_substep = [&](bool last) {
        bodies_.half_state(Pose::substep, Pose::half, gravity, substep);
        bodies_.place(Pose::half, kind_.data(), limits_, false, position_.data(),
                      velocity_density_.data(), flags_.data(), counters_.data());
        bodies_.contact_pass(view(position_, velocity_density_), walker,
                             static_cast<float>(0.5 * substep), static_cast<float>(substep),
                             counters_.data());
        bodies_.commit_history();
        bodies_.sum_loads(Pose::half, false, true);
        bodies_.full_step(Pose::substep, Pose::half, last ? Pose::end : Pose::substep, gravity,
                          substep, last, limits_);
      };
      // One rank: all but the last one or two as a graph of two sub-steps (the springs' history
      // buffers swap at each, so two make a period and leave them as they were), replayed.
      // Several ranks sum the loads through the host inside each sub-step: launched one by one.
      const int pairs = exchange_ ? 0 : (substeps - 1) / 2;
      if (pairs > 0) {
        substep_graph_.record_and_replay(
            [&](cudaStream_t stream) {
              bodies_.launch_on(stream);
              try {
                dem_substep(false);
                dem_substep(false);
              } catch (...) {
                bodies_.launch_on(nullptr);
                throw;
              }
              bodies_.launch_on(nullptr);
            },
            pairs);
      }
      for (int k = 2 * pairs; k < substeps; ++k) dem_substep(k + 1 == substeps);
    }
    bodies_.place(Pose::end, kind_.data(), limits_, true, position_.data(),
                  velocity_density_.data(), flags_.data(), counters_.data());
    bodies_.finish_step();
    report.dem_substeps = substeps;
    timer_.mark("bodies");
  }

  // Reads the step's counters and reports its lost or non-finite particles (step_checks.cuh);
  // the sort arrays and the second state buffer are free between steps.
  void report_checks(double time, StepReport& report) {
    const cuda::CheckedArrays arrays{position_.data(),
                                     velocity_density_.data(),
                                     id_.data(),
                                     flags_.data(),
                                     counters_.data(),
                                     listed_count_.data(),
                                     scratch_[0].data(),
                                     scratch_[1].data(),
                                     scratch_[2].data(),
                                     other_position_.data(),
                                     other_velocity_density_.data()};
    cuda::report_step_checks(arrays, count_, time, report);
  }

  SolverSettings settings_;
  ParticleLimits limits_;
  std::uint32_t count_ = 0;
  std::size_t capacity_ = 0;
  std::size_t allocated_bytes_ = 0;
  DeviceBuffer<Vector3d> position_, other_position_;
  DeviceBuffer<float4> velocity_density_, other_velocity_density_, previous_;
  DeviceBuffer<std::uint32_t> kind_, id_;
  DeviceBuffer<std::uint32_t> scratch_[4];  // sort keys (0, 1) and values (2, 3)
  DeviceBuffer<std::uint8_t> flags_;
  DeviceBuffer<std::uint32_t> cell_begin_;
  DeviceBuffer<std::uint8_t> sort_scratch_;
  DeviceBuffer<cuda::StepCounters> counters_;
  cuda::SubstepGraph substep_graph_;  // the DEM sub-steps of one rank (advance_with_bodies)
  DeviceBuffer<std::uint32_t> listed_count_;
  cuda::PhaseTimer timer_;
  cuda::CudaRigidBodies bodies_;
  // Several ranks (rank_exchange.hpp, rank_staging.cuh).
  RankExchange* exchange_ = nullptr;
  double reach_ = 0.0;            // interaction radius (join_ranks)
  double motion_limit_ = 0.0;     // m per step a particle may move
  std::uint32_t halo_count_ = 0;  // entries of count_ that are halo copies
  // kHaloCopy or kHaloBeyondReach for a copy of another rank's particle (device_particle_view.cuh).
  DeviceBuffer<std::uint8_t> halo_;
  DeviceBuffer<std::uint8_t> other_halo_, select_scratch_;
  cuda::RankStaging staging_;
  // An overlapped step made the next step's exchange (corrector_overlapped): its result and the
  // interior it was made for.
  bool exchanged_ahead_ = false;
  ExchangeInterior ahead_interior_;
  ParticleState ahead_incoming_;
  std::vector<std::uint8_t> ahead_halo_;
};

}  // namespace

int cuda_device_count() {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess) {
    cudaGetLastError();  // clear the sticky "no driver / no device" error
    return 0;
  }
  return count;
}

std::unique_ptr<Backend> make_cuda_backend(const SolverSettings& settings) {
  return std::make_unique<CudaBackend>(settings);
}

}  // namespace scree
