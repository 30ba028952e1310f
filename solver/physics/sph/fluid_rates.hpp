// The whole per-particle SPH interaction: walk the neighbour cells, test distances, evaluate the
// momentum and continuity terms, return the rates of particle a. Gather form (each particle sums
// its own terms, no atomics), so results do not depend on thread count or order of threads.
// Called by the OpenMP loop (one iteration per particle) and by the CUDA kernel (one thread per
// particle): the one physics of both backends.
//
//   momentum (Monaghan 1992, eq. 3.1 with 4.1):
//     dv_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab) grad_a W_ab + g   [+ laminar]
//   continuity (Monaghan 1992, eq. 2.7):  drho_a/dt = sum_b m_b v_ab . grad_a W_ab  [+ diffusion]
//   time-step constraint inputs: |f_a| and max_b |h v_ab . r_ab / (r_ab^2 + eta^2)|
//   (Monaghan & Kos 1999; the seed's "stability constraints").
// Boundary particles (DBC, Crespo et al. 2007, CMC 5:173) only integrate continuity from fluid
// neighbours; fluid particles see fluid, boundary and body neighbours. Body particles (rigid
// bodies) integrate continuity like boundaries and also sum the momentum terms of their fluid
// neighbours, without gravity: m_a times that acceleration is the fluid's force on the particle,
// equal and opposite to what its neighbours feel (Monaghan et al. 2003; Canelas et al. 2016).
// Density diffusion acts between fluid particles and across the fluid-body interface (the seed's
// "delta terms"), not across DBC walls (see below).
// With kShifting the same walk also sums, for fluid particles, the particle-shifting terms
// grad C and div r (shifting.hpp) over fluid, wall and body neighbours; without it they are not
// computed and the other sums are unchanged.
// With kTensile the pressure term of fluid-fluid pairs gets Monaghan's artificial stress
// f_ab^4 (R_a + R_b) (Monaghan 2000; tensile_correction.hpp); without it the pass is the plain
// one above.
#pragma once

#include <cstdint>

#include "solver/physics/host_device.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/sph/artificial_viscosity.hpp"
#include "solver/physics/sph/fluid_model.hpp"
#include "solver/physics/sph/laminar_viscosity.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

struct ParticleRates {
  Vector3f acceleration;       // dv/dt: fluid with gravity; body from the fluid only; walls 0
  float density_rate;          // drho/dt
  float maximum_viscous_rate;  // max_b |h v_ab . r_ab / (r^2 + eta^2)|, for the CFL constraint
  ShiftingSums shifting;       // fluid particles, with kShifting only
};

// Particle a's values that its pair terms use.
struct FluidPairCentre {
  Vector3f velocity;
  float density;
  float pressure_term;  // P_a / rho_a^2
  float sound_speed;    // c(rho_a)
  ParticleType type;    // (a type, not two flags: loop-invariant tests a compiler can vectorise)
  float inverse_reference_kernel;  // 1 / W(dp), the normalisation of f_ab (with kTensile only)
};

// Neighbour b's values, with r_ab = r_a - r_b inside the support (0 < |r_ab| < 2h).
struct FluidPairNeighbour {
  Vector3f r_ab;
  float distance_squared;
  Vector3f velocity;
  float density;
  float pressure_term;  // P_b / rho_b^2
  std::uint32_t kind;
};

// What one pair adds to particle a's sums (shifting terms with kShifting only).
struct FluidPairTerms {
  Vector3f acceleration = {0.0f, 0.0f, 0.0f};
  float density_rate = 0.0f;
  float diffusion_rate = 0.0f;
  float viscous_rate = 0.0f;  // |h v_ab . r_ab / (r^2 + eta^2)|, for the maximum
  Vector3f concentration_gradient = {0.0f, 0.0f, 0.0f};
  float position_divergence = 0.0f;
  bool blocks_shifting = false;  // nobound: a wall neighbour
};

// The terms of one pair (a, b): the equations at the top of this file, the one formula both
// backends use. Written with local values (no stores under conditions) so that a compiler can
// evaluate several pairs at once: the CPU backend's pair loop is vectorised. kExponent = seven:
// the caller knows gamma = 7 (TaitExponent).
template <bool kShifting, bool kTensile, TaitExponent kExponent = TaitExponent::any, class Kernel>
SCREE_HOSTDEVICE SCREE_FORCEINLINE FluidPairTerms fluid_pair_terms(const FluidPairCentre& a,
                                                                   FluidPairNeighbour b,
                                                                   const FluidModel& model,
                                                                   const Kernel& kernel) {
  const float h = model.smoothing_length;
  const bool fluid_b = is_fluid(b.kind);
  const float distance = sqrtf(b.distance_squared);
  const float gradient_factor = kernel.gradient_over_distance(distance);  // grad W = r_ab*f
  const float mass_b = fluid_b ? model.fluid_particle_mass : model.boundary_particle_mass;
  const Vector3f v_ab = a.velocity - b.velocity;
  const float velocity_dot_position = dot(v_ab, b.r_ab);
  const float position_dot_gradient = b.distance_squared * gradient_factor;
  const float inverse_softened_distance = 1.0f / (b.distance_squared + model.eta_squared);

  const float density_rate = mass_b * velocity_dot_position * gradient_factor;
  const float viscous_rate = fabsf(h * velocity_dot_position * inverse_softened_distance);
  if (a.type == ParticleType::boundary) {  // DBC walls integrate continuity only
    return {{0.0f, 0.0f, 0.0f}, density_rate, 0.0f, viscous_rate, {0.0f, 0.0f, 0.0f}, 0.0f, false};
  }
  const bool wall_b = particle_type(b.kind) == ParticleType::boundary;
  ShiftingPairTerms shifting = {{0.0f, 0.0f, 0.0f}, 0.0f};
  bool blocks_shifting = false;
  if constexpr (kShifting) {
    if (a.type == ParticleType::fluid) {
      shifting =
          shifting_pair_terms(mass_b / b.density, b.r_ab, gradient_factor, position_dot_gradient);
      blocks_shifting = wall_b && model.shifting.mode == ShiftingMode::nobound;
    }
  }

  // Momentum: pressure and viscosity (ViscoBoundFactor between fluid and solid).
  float pair_factor = a.pressure_term + b.pressure_term;
  const bool fluid_pair = a.type == ParticleType::fluid && fluid_b;
  if constexpr (kTensile) {
    if (fluid_pair) {
      pair_factor += artificial_stress_term(model.tensile_correction.epsilon,
                                            kernel.value(distance) * a.inverse_reference_kernel,
                                            a.pressure_term, b.pressure_term);
    }
  }
  const float viscosity_scale = fluid_pair ? 1.0f : model.viscosity_boundary_factor;
  Vector3f acceleration;
  if (model.viscosity_treatment == ViscosityTreatment::artificial) {
    if (velocity_dot_position < 0.0f) {  // Monaghan's Pi_ab acts on approaching pairs only
      const float mean_sound_speed =
          0.5f * (a.sound_speed + model.equation_of_state.sound_speed<kExponent>(b.density));
      pair_factor += artificial_viscosity_pi(model.viscosity * viscosity_scale, h,
                                             velocity_dot_position, inverse_softened_distance,
                                             mean_sound_speed, 0.5f * (a.density + b.density));
    }
    acceleration = -(mass_b * pair_factor * gradient_factor) * b.r_ab;
  } else {
    acceleration = -(mass_b * pair_factor * gradient_factor) * b.r_ab;
    acceleration +=
        laminar_viscosity_factor(model.viscosity * viscosity_scale, mass_b, position_dot_gradient,
                                 a.density, b.density, inverse_softened_distance) *
        v_ab;
  }

  // Density diffusion between fluid particles and across fluid-body pairs, not across walls:
  // DBC wall densities do not follow the hydrostatic profile (deep wall layers stay at rho0),
  // so diffusing across the wall would pull the fluid next to it off equilibrium
  // (DualSPHysics's DDT2 variant).
  const DensityDiffusionModel& diffusion = model.density_diffusion;
  float diffusion_rate = 0.0f;
  if (diffusion.type != DensityDiffusion::none && !wall_b) {
    diffusion_rate =
        diffusion.rate<kExponent>(b.r_ab, a.density, b.density, model.equation_of_state, mass_b,
                                  position_dot_gradient, inverse_softened_distance);
  }
  return {acceleration,
          density_rate,
          diffusion_rate,
          viscous_rate,
          shifting.concentration_gradient,
          shifting.position_divergence,
          blocks_shifting};
}

// The sums of one particle a over its neighbours, in the order the candidates are visited.
// compute_fluid_rates (the GPU's path) feeds it every candidate of the walk; the CPU backend
// filters the candidates first and sums the same pair terms (openmp/candidate_filter.hpp).
// View: position(i) -> Vector3d, velocity(i) -> Vector3f, density(i), kind(i), and
// pressure_term(i) = P_i / rho_i^2 (from the equation of state; a backend may store or compute it).
template <bool kShifting, bool kTensile, class Kernel>
struct FluidRatesSum {
  Vector3d position_a;
  FluidPairCentre centre;

  Vector3f acceleration = {0.0f, 0.0f, 0.0f};
  float density_rate = 0.0f;
  float diffusion_rate = 0.0f;
  float maximum_viscous_rate = 0.0f;
  ShiftingSums shifting;

  template <class View>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE FluidRatesSum(std::uint32_t a, const View& particles,
                                                   const FluidModel& model, const Kernel& kernel) {
    position_a = particles.position(a);
    centre.velocity = particles.velocity(a);
    centre.density = particles.density(a);
    const ParticleType type_a = particle_type(particles.kind(a));
    centre.type = type_a;
    centre.pressure_term = particles.pressure_term(a);
    centre.sound_speed = model.equation_of_state.sound_speed(centre.density);
    centre.inverse_reference_kernel = 0.0f;
    if constexpr (kTensile) {
      centre.inverse_reference_kernel =
          1.0f / kernel.value(model.tensile_correction.reference_distance);
    }
  }

  // One candidate b of the walk; `shifted_position_a` is position_a - shift (the periodic image
  // offset of b's run). Skips solid-solid pairs (no SPH: the DEM's business), b = a and
  // candidates outside the support; adds the pair's terms otherwise.
  template <class View>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void add_candidate(std::uint32_t b,
                                                        const Vector3d& shifted_position_a,
                                                        const View& particles,
                                                        const FluidModel& model,
                                                        const Kernel& kernel) {
    const std::uint32_t kind_b = particles.kind(b);
    if (!pairs_with_kind(kind_b)) return;
    const Vector3f r_ab = to_float(shifted_position_a - particles.position(b));
    const float distance_squared = squared_norm(r_ab);
    if (!inside_support(distance_squared, model)) return;
    add_pair(b, kind_b, r_ab, distance_squared, particles, model, kernel);
  }

  // add_candidate's two tests: a solid pairs with fluid only; b = a (distance 0) and candidates
  // at or beyond the support do not pair.
  SCREE_HOSTDEVICE SCREE_FORCEINLINE bool pairs_with_kind(std::uint32_t kind_b) const {
    return centre.type == ParticleType::fluid || is_fluid(kind_b);
  }
  SCREE_HOSTDEVICE SCREE_FORCEINLINE static bool inside_support(float distance_squared,
                                                                const FluidModel& model) {
    return distance_squared < model.support_squared && distance_squared >= 1e-18f;
  }

  // The terms of a pair that passed both tests, with its r_ab and |r_ab|^2.
  template <class View>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void add_pair(std::uint32_t b, std::uint32_t kind_b,
                                                   const Vector3f& r_ab, float distance_squared,
                                                   const View& particles, const FluidModel& model,
                                                   const Kernel& kernel) {
    // Walls use no pressure term (and the GPU's view computes it from the density).
    const float pressure_term_b =
        centre.type == ParticleType::boundary ? 0.0f : particles.pressure_term(b);
    const FluidPairNeighbour neighbour{
        r_ab,  distance_squared, particles.velocity(b), particles.density(b), pressure_term_b,
        kind_b};
    add(fluid_pair_terms<kShifting, kTensile>(centre, neighbour, model, kernel));
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE void add(const FluidPairTerms& terms) {
    acceleration += terms.acceleration;
    density_rate += terms.density_rate;
    diffusion_rate += terms.diffusion_rate;
    maximum_viscous_rate =
        terms.viscous_rate > maximum_viscous_rate ? terms.viscous_rate : maximum_viscous_rate;
    if constexpr (kShifting) {
      shifting.concentration_gradient += terms.concentration_gradient;
      shifting.position_divergence += terms.position_divergence;
      shifting.blocked = shifting.blocked || terms.blocks_shifting;
    }
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE ParticleRates finish(const FluidModel& model) const {
    ParticleRates rates;
    if (centre.type == ParticleType::fluid) {
      rates.acceleration = acceleration + model.gravity;
    } else if (centre.type == ParticleType::boundary) {
      rates.acceleration = {0.0f, 0.0f, 0.0f};
    } else {
      rates.acceleration = acceleration;  // a body particle: the fluid's pull only
    }
    rates.density_rate = density_rate + diffusion_rate;
    rates.maximum_viscous_rate = maximum_viscous_rate;
    rates.shifting = shifting;
    return rates;
  }
};

// Walker: for_each_segment(position, visit(begin, end, shift)).
template <bool kShifting = false, bool kTensile = false, class Kernel, class View, class Walker>
SCREE_HOSTDEVICE ParticleRates compute_fluid_rates(std::uint32_t a, const View& particles,
                                                   const Walker& walker, const FluidModel& model,
                                                   const Kernel& kernel) {
  FluidRatesSum<kShifting, kTensile, Kernel> sum(a, particles, model, kernel);
  walker.for_each_segment(sum.position_a,
                          [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift) {
                            const Vector3d shifted_position_a = sum.position_a - shift;
                            for (std::uint32_t b = begin; b < end; ++b)
                              sum.add_candidate(b, shifted_position_a, particles, model, kernel);
                          });
  return sum.finish(model);
}

}  // namespace scree
