// The kernels of one CUDA time step. Each is a thin loop body (one thread per particle) around the
// shared HOSTDEVICE functions: CellGrid::cell_of, compute_fluid_rates, symplectic_predictor /
// symplectic_corrector, verlet_update and check_particle. No physics formula lives here.
#pragma once

#include <cstdint>
#include <cub/block/block_reduce.cuh>

#include "solver/backend/cuda/device_particle_view.cuh"
#include "solver/backend/particle_checks.hpp"
#include "solver/integrators/symplectic.hpp"
#include "solver/integrators/verlet.hpp"
#include "solver/neighbors/cell_grid.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/sph/fluid_rates.hpp"

namespace scree::cuda {

constexpr int kBlockSize = 128;

inline unsigned int block_count(std::uint32_t count) {
  return (count + kBlockSize - 1) / kBlockSize;
}

// Sort keys: the cell of each particle; particles flagged for removal get cell_count, so the sort
// moves them behind all cells and the cell table leaves them out (as the CPU backend does).
__global__ void cell_keys_kernel(CellGrid grid, const Vector3d* __restrict__ positions,
                                 const std::uint8_t* __restrict__ status, std::uint32_t count,
                                 std::uint32_t* __restrict__ keys,
                                 std::uint32_t* __restrict__ order) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  keys[i] = status[i] ? grid.cell_count() : grid.linear_index(grid.cell_of(positions[i]));
  order[i] = i;
}

// cell_begin[c] = first sorted index with key >= c, for c in [0, cell_count]. Keys are sorted
// and at most cell_count; each particle fills the empty cells between its predecessor's key and
// its own (gaps inside the occupied range are short: at most a row or so of cells).
__global__ void cell_ranges_kernel(const std::uint32_t* __restrict__ sorted_keys,
                                   std::uint32_t count, std::uint32_t* __restrict__ cell_begin) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i == 0 || i >= count) return;
  const std::uint32_t key = sorted_keys[i];
  for (std::uint32_t cell = sorted_keys[i - 1] + 1; cell <= key; ++cell) cell_begin[cell] = i;
}

// The cells before the first key (begin 0) and after the last (begin = count), one thread per
// cell: below and above the particles there can be hundreds of thousands of empty cells.
__global__ void cell_range_ends_kernel(const std::uint32_t* __restrict__ sorted_keys,
                                       std::uint32_t count, std::uint32_t cell_count,
                                       std::uint32_t* __restrict__ cell_begin) {
  const std::uint32_t cell = blockIdx.x * blockDim.x + threadIdx.x;
  if (cell > cell_count) return;
  if (cell <= sorted_keys[0]) {
    cell_begin[cell] = 0;
  } else if (cell > sorted_keys[count - 1]) {
    cell_begin[cell] = count;
  }
}

// Gathers the particles into cell order: target[j] = source[order[j]].
__global__ void reorder_kernel(
    const std::uint32_t* __restrict__ order, std::uint32_t kept,
    const Vector3d* __restrict__ positions, const float4* __restrict__ velocity_density,
    const std::uint32_t* __restrict__ kinds, const std::uint32_t* __restrict__ ids,
    Vector3d* __restrict__ sorted_positions, float4* __restrict__ sorted_velocity_density,
    std::uint32_t* __restrict__ sorted_kinds, std::uint32_t* __restrict__ sorted_ids) {
  const std::uint32_t j = blockIdx.x * blockDim.x + threadIdx.x;
  if (j >= kept) return;
  const std::uint32_t source = order[j];
  sorted_positions[j] = positions[source];
  sorted_velocity_density[j] = velocity_density[source];
  sorted_kinds[j] = kinds[source];
  sorted_ids[j] = ids[source];
}

__global__ void reorder_float4_kernel(const std::uint32_t* __restrict__ order, std::uint32_t kept,
                                      const float4* __restrict__ values,
                                      float4* __restrict__ sorted_values) {
  const std::uint32_t j = blockIdx.x * blockDim.x + threadIdx.x;
  if (j >= kept) return;
  sorted_values[j] = values[order[j]];
}

__global__ void reorder_bytes_kernel(const std::uint32_t* __restrict__ order, std::uint32_t kept,
                                     const std::uint8_t* __restrict__ values,
                                     std::uint8_t* __restrict__ sorted_values) {
  const std::uint32_t j = blockIdx.x * blockDim.x + threadIdx.x;
  if (j >= kept) return;
  sorted_values[j] = values[order[j]];
}

// Non-negative floats order as their int bit patterns, so atomicMax on the bits is a float max.
__device__ __forceinline__ void atomic_max_non_negative(float* address, float value) {
  atomicMax(reinterpret_cast<int*>(address), __float_as_int(value));
}

struct MaximumOperation {
  __device__ __forceinline__ float operator()(float a, float b) const { return a > b ? a : b; }
};

// The time-step inputs of the pass: block maxima (CUB), one atomic per block. Values that are
// NaN are skipped, as the CPU's `if (force > maximum_force)` skips them.
__device__ __forceinline__ void reduce_time_step_inputs(float force, float viscous_rate,
                                                        StepCounters* counters) {
  using BlockReduce = cub::BlockReduce<float, kBlockSize>;
  __shared__ typename BlockReduce::TempStorage force_storage;
  __shared__ typename BlockReduce::TempStorage viscous_storage;
  const float block_force =
      BlockReduce(force_storage).Reduce(force > 0.0f ? force : 0.0f, MaximumOperation());
  const float block_viscous =
      BlockReduce(viscous_storage)
          .Reduce(viscous_rate > 0.0f ? viscous_rate : 0.0f, MaximumOperation());
  if (threadIdx.x == 0) {
    atomic_max_non_negative(&counters->maximum_force, block_force);
    atomic_max_non_negative(&counters->maximum_viscous_rate, block_viscous);
  }
}

// P / rho^2 of every particle from its density (TaitEquationOfState::pressure, as the CPU
// backend's pressure-term array), for the interaction pass that follows: one load per neighbour
// instead of the equation of state and a division per pair.
__global__ void pressure_terms_kernel(const float4* __restrict__ velocity_density,
                                      std::uint32_t count, TaitEquationOfState equation_of_state,
                                      float* __restrict__ pressure_terms) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  pressure_terms[i] = equation_of_state.pressure_term(velocity_density[i].w);
}

// Interaction pass at the start of a step: rates[a] = (dv_a/dt, drho_a/dt), plus the maxima that
// set dt (CPU: OpenmpBackend::compute_rates). With kShifting (Verlet's pass) it also writes the
// shift velocity s_a of each particle (shifting_velocity; zero for solids) to shift_velocities.
// kTensile: Monaghan's artificial stress in the fluid-fluid pressure terms
// (tensile_correction.hpp).
// Both interaction passes are held to 64 registers (8 blocks of kBlockSize per SM): 72 unbounded,
// one block per SM fewer (docs/benchmarks.md, "Stored pressure term"). At sm_90 (ptxas
// -warn-spills) the instantiations without shifting do not spill, but for the cubic spline's
// rates pass with tensile correction (16 bytes); with shifting the rates pass spills 60-72 bytes
// and the corrector 4-16.
template <class Kernel, bool kShifting = false, bool kTensile = false>
__global__ void __launch_bounds__(kBlockSize, 8)
    rates_kernel(DeviceParticleView particles, CellNeighbourWalker walker, FluidModel model,
                 Kernel kernel, std::uint32_t count, float4* __restrict__ rates,
                 StepCounters* counters, Vector3d* __restrict__ shift_velocities = nullptr) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  float force = 0.0f;
  float viscous_rate = 0.0f;
  if (a < count) {
    // The halo beyond reach walks nothing: its sums are empty, so a fluid copy gets gravity alone
    // (OpenmpBackend::clear_rates zeroes its far halo instead). No owned particle reads these
    // copies in either pass, and the next exchange replaces them.
    const ParticleRates result =
        particles.beyond_reach(a)
            ? FluidRatesSum<kShifting, kTensile, Kernel>(a, particles, model, kernel).finish(model)
            : compute_fluid_rates<kShifting, kTensile>(a, particles, walker, model, kernel);
    rates[a] = make_float4(result.acceleration.x, result.acceleration.y, result.acceleration.z,
                           result.density_rate);
    if constexpr (kShifting) {
      const Vector3f shift_velocity =
          is_fluid(particles.kind(a)) ? shifting_velocity(model.shifting, model.smoothing_length,
                                                          result.shifting, particles.velocity(a))
                                      : Vector3f{0.0f, 0.0f, 0.0f};
      shift_velocities[a] = to_double(shift_velocity);  // exact; read back as float
    }
    // Only fluid accelerations bound dt: a body particle's is the fluid's pull on it (its body
    // moves it), a wall's is zero (as OpenmpBackend::compute_rates).
    force = is_fluid(particles.kind(a)) ? norm(result.acceleration) : 0.0f;
    viscous_rate = result.maximum_viscous_rate;
    if (particles.in_halo(a)) force = viscous_rate = 0.0f;  // the owner bounds dt with it
  }
  reduce_time_step_inputs(force, viscous_rate, counters);
}

// Symplectic predictor: half[i] from start[i] and the rates, which `half_velocity_density` holds
// on entry (the half-step buffer doubles as the rates buffer: 16 bytes per particle saved).
__global__ void symplectic_predictor_kernel(const Vector3d* __restrict__ positions,
                                            const float4* __restrict__ velocity_density,
                                            const std::uint32_t* __restrict__ kinds,
                                            std::uint32_t count, double dt, float reference_density,
                                            Vector3d* __restrict__ half_positions,
                                            float4* __restrict__ half_velocity_density) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  const float4 rate = half_velocity_density[i];
  const ParticleSnapshot half =
      symplectic_predictor(load_snapshot(positions, velocity_density, i), {rate.x, rate.y, rate.z},
                           rate.w, dt, is_fluid(kinds[i]), reference_density);
  store_snapshot(half_positions, half_velocity_density, i, half);
}

// Records the outcome of check_particle: a flag for removal at the next sort, or the lowest index
// with a non-finite state (the run stops; the CPU reports the first such index too).
__device__ __forceinline__ void record_status(ParticleStatus status, std::uint32_t i,
                                              std::uint8_t* __restrict__ flags,
                                              StepCounters* counters) {
  if (status == ParticleStatus::non_finite) {
    atomicMin(&counters->first_non_finite, i);
  } else if (status != ParticleStatus::ok) {
    flags[i] = static_cast<std::uint8_t>(status);
    atomicAdd(&counters->flagged, 1u);
  }
}

// Where the half-step pass puts the fluid's force on the particles of moving bodies: per member
// (index id - first_member_id), m_a times the fluid's acceleration of the particle.
struct BodyCoupling {
  Vector3f* __restrict__ fluid_force = nullptr;
  std::uint32_t first_member_id = 0;
  std::uint32_t member_count = 0;
  float body_particle_mass = 0.0f;
};

// The particles one launch of the half-step pass covers: all, or those with group[a] == wanted
// (an overlapped exchange on several ranks runs the pass in two groups, cuda_backend.cu).
struct PassGroup {
  const std::uint8_t* __restrict__ group = nullptr;
  std::uint8_t wanted = 0;
  __device__ __forceinline__ bool contains(std::uint32_t a) const {
    return group == nullptr || group[a] == wanted;
  }
};

// Interaction pass at the half step fused with the corrector and the particle checks: thread a
// reads the half-step state of its neighbours and writes only its own end state into the start
// buffer, which no other thread reads in this pass. With moving bodies (kBodies), a body
// particle leaves its fluid force per member instead and is checked where its body places it.
// With kShifting a fluid particle's end position gets its shift (shifting.hpp; |u| at the half
// step, as OpenmpBackend::step_symplectic). kTensile as in rates_kernel. The halo is skipped: its
// copies leave at the next exchange, their owners advance them.
template <class Kernel, bool kBodies = false, bool kShifting = false, bool kTensile = false>
__global__ void __launch_bounds__(kBlockSize, 8)
    corrector_kernel(DeviceParticleView half_particles, CellNeighbourWalker walker,
                     FluidModel model, Kernel kernel, std::uint32_t count, double dt,
                     ParticleLimits limits, Vector3d* __restrict__ positions,
                     float4* __restrict__ velocity_density, std::uint8_t* __restrict__ flags,
                     StepCounters* counters, BodyCoupling coupling = {}, PassGroup pass = {}) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= count || half_particles.in_halo(a) || !pass.contains(a)) return;
  const ParticleRates rates =
      compute_fluid_rates<kShifting, kTensile>(a, half_particles, walker, model, kernel);
  const std::uint32_t kind = half_particles.kind(a);
  ParticleSnapshot end = symplectic_corrector(
      load_snapshot(positions, velocity_density, a), half_particles.density(a), rates.acceleration,
      rates.density_rate, dt, is_fluid(kind), model.equation_of_state.reference_density);
  if constexpr (kShifting) {
    if (is_fluid(kind)) {
      const Vector3f shift_velocity = shifting_velocity(model.shifting, model.smoothing_length,
                                                        rates.shifting, half_particles.velocity(a));
      end.position += shifting_displacement(model.shifting, shift_velocity, dt);
    }
  }
  if constexpr (kBodies) {
    if (particle_type(kind) == ParticleType::body) {
      const std::uint32_t member = half_particles.id(a) - coupling.first_member_id;
      if (member < coupling.member_count)
        coupling.fluid_force[member] = coupling.body_particle_mass * rates.acceleration;
      store_snapshot(positions, velocity_density, a, end);
      return;
    }
  }
  const ParticleStatus status =
      check_particle(limits, kind, end.position, end.velocity, end.density);
  store_snapshot(positions, velocity_density, a, end);
  record_status(status, a, flags, counters);
}

// Verlet update and particle checks; `rates` from rates_kernel, `previous` holds (v, rho)^{n-1}
// and receives (v, rho)^n. With kShifting a fluid particle's new position gets its shift from the
// shift velocities rates_kernel wrote.
template <bool kShifting = false>
__global__ void verlet_kernel(const float4* __restrict__ rates, const std::uint32_t* kinds,
                              std::uint32_t count, double dt, bool decoupling,
                              float reference_density, ParticleLimits limits,
                              Vector3d* __restrict__ positions,
                              float4* __restrict__ velocity_density, float4* __restrict__ previous,
                              std::uint8_t* __restrict__ flags, StepCounters* counters,
                              ShiftingModel shifting = {},
                              const Vector3d* __restrict__ shift_velocities = nullptr,
                              const std::uint8_t* __restrict__ halo = nullptr) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count) return;
  const ParticleSnapshot current = load_snapshot(positions, velocity_density, i);
  const float4 before = previous[i];
  const float4 rate = rates[i];
  const std::uint32_t kind = kinds[i];
  ParticleSnapshot next =
      verlet_update(current, {before.x, before.y, before.z}, before.w, {rate.x, rate.y, rate.z},
                    rate.w, dt, decoupling, is_fluid(kind), reference_density);
  if constexpr (kShifting) {
    if (is_fluid(kind))
      next.position += shifting_displacement(shifting, to_float(shift_velocities[i]), dt);
  }
  previous[i] =
      make_float4(current.velocity.x, current.velocity.y, current.velocity.z, current.density);
  if (halo && halo[i]) {  // its owner checks (and wraps) it
    store_snapshot(positions, velocity_density, i, next);
    return;
  }
  const ParticleStatus status =
      check_particle(limits, kind, next.position, next.velocity, next.density);
  store_snapshot(positions, velocity_density, i, next);
  record_status(status, i, flags, counters);
}

// Lists the flagged particles (any order; the host sorts the short list into index order).
__global__ void list_flagged_kernel(const std::uint8_t* __restrict__ flags, std::uint32_t count,
                                    std::uint32_t* __restrict__ list,
                                    std::uint32_t* __restrict__ listed) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= count || flags[i] == 0) return;
  list[atomicAdd(listed, 1u)] = i;
}

// Packs the state of the listed particles (for the lost-particle report).
__global__ void gather_listed_kernel(
    const std::uint32_t* __restrict__ list, std::uint32_t listed,
    const Vector3d* __restrict__ positions, const float4* __restrict__ velocity_density,
    const std::uint32_t* __restrict__ ids, const std::uint8_t* __restrict__ flags,
    Vector3d* __restrict__ listed_positions, float4* __restrict__ listed_velocity_density,
    std::uint32_t* __restrict__ listed_ids, std::uint32_t* __restrict__ listed_flags) {
  const std::uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= listed) return;
  const std::uint32_t i = list[k];
  listed_positions[k] = positions[i];
  listed_velocity_density[k] = velocity_density[i];
  listed_ids[k] = ids[i];
  listed_flags[k] = flags[i];
}

}  // namespace scree::cuda
