// The particle view and small device-side helpers of the CUDA backend.
//
// DeviceParticleView is the `View` of compute_fluid_rates (solver/physics/sph/fluid_rates.hpp):
// positions in double (as on the CPU, so both backends test the same distances), velocity and
// density packed in one float4 (one 16-byte load per neighbour), and P/rho^2 read from
// `pressure_terms`, which pressure_terms_kernel fills before each pass with the very equation of
// state the CPU backend evaluates into its pressure-term array
// (TaitEquationOfState::pressure_term), into a sort array that is free during the passes (no bytes
// per particle added). It is also the `View` of compute_dem_contacts
// (solver/physics/dem/dem_contacts.hpp), which keys the contact springs by the partner's id.
#pragma once

#include <cuda_runtime.h>

#include <cstdint>

#include "solver/integrators/symplectic.hpp"
#include "solver/physics/vector3.hpp"

namespace scree::cuda {

// Values of the halo mask: an owned particle, a halo copy, a halo copy beyond reach of the part.
inline constexpr std::uint8_t kOwned = 0;
inline constexpr std::uint8_t kHaloCopy = 1;
inline constexpr std::uint8_t kHaloBeyondReach = 2;

struct DeviceParticleView {
  const Vector3d* __restrict__ positions;
  const float4* __restrict__ velocity_density;
  const std::uint32_t* __restrict__ kinds;
  const std::uint32_t* __restrict__ ids;
  // On several ranks (rank_staging.cuh): nonzero for the halo copies of other ranks' particles,
  // which bound no dt and enter no check (null on one rank); kHaloBeyondReach for those further
  // than an interaction radius and two motion allowances from the rank's part, whose start pass
  // no owned particle needs (docs/distributed.md, "Halo").
  const std::uint8_t* __restrict__ halo = nullptr;
  // P / rho^2 per particle (pressure_terms_kernel) in the views of the interaction passes.
  const float* __restrict__ pressure_terms = nullptr;

  __device__ __forceinline__ bool in_halo(std::uint32_t i) const { return halo && halo[i]; }
  __device__ __forceinline__ bool beyond_reach(std::uint32_t i) const {
    return halo && halo[i] == kHaloBeyondReach;
  }
  __device__ __forceinline__ Vector3d position(std::uint32_t i) const { return positions[i]; }
  __device__ __forceinline__ Vector3f velocity(std::uint32_t i) const {
    const float4 packed = velocity_density[i];
    return {packed.x, packed.y, packed.z};
  }
  __device__ __forceinline__ float density(std::uint32_t i) const { return velocity_density[i].w; }
  // P / rho^2 as stored by pressure_terms_kernel; only the interaction passes ask (their views
  // come from CudaBackend::fluid_view).
  __device__ __forceinline__ float pressure_term(std::uint32_t i) const {
    return pressure_terms[i];
  }
  __device__ __forceinline__ std::uint32_t kind(std::uint32_t i) const { return kinds[i]; }
  __device__ __forceinline__ std::uint32_t id(std::uint32_t i) const { return ids[i]; }
};

__device__ __forceinline__ ParticleSnapshot load_snapshot(const Vector3d* positions,
                                                          const float4* velocity_density,
                                                          std::uint32_t i) {
  const float4 packed = velocity_density[i];
  return {positions[i], {packed.x, packed.y, packed.z}, packed.w};
}

__device__ __forceinline__ void store_snapshot(Vector3d* positions, float4* velocity_density,
                                               std::uint32_t i, const ParticleSnapshot& state) {
  positions[i] = state.position;
  velocity_density[i] =
      make_float4(state.velocity.x, state.velocity.y, state.velocity.z, state.density);
}

// Per-step results gathered on the device and read back once per step.
struct StepCounters {
  float maximum_force;                  // max_a |dv_a/dt| (non-negative: compared as int bits)
  float maximum_viscous_rate;           // max_a max_b |h v_ab.r_ab/(r^2+eta^2)|
  std::uint32_t flagged;                // particles that left the domain or the density range
  std::uint32_t first_non_finite;       // lowest index with a NaN/Inf state (n when none)
  float minimum_contact_time_step;      // min over body particles of the DEM bound (positive)
  std::uint32_t contact_candidates;     // candidates gathered at the step's start (all members)
  unsigned long long contact_overflow;  // contacts beyond kContactCapacity in this step
};

inline StepCounters initial_step_counters(std::uint32_t count) {
  StepCounters counters{};
  counters.first_non_finite = count;
  counters.minimum_contact_time_step = 3.0e38f;  // DemParticleResult's "no contact"
  return counters;
}

}  // namespace scree::cuda
