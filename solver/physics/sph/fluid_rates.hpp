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

// View: position(i) -> Vector3d, velocity(i) -> Vector3f, density(i), kind(i), and
// pressure_term(i) = P_i / rho_i^2 (from the equation of state; a backend may store or compute it).
// Walker: for_each_segment(position, visit(begin, end, shift)).
template <bool kShifting = false, bool kTensile = false, class Kernel, class View, class Walker>
SCREE_HOSTDEVICE ParticleRates compute_fluid_rates(std::uint32_t a, const View& particles,
                                                   const Walker& walker, const FluidModel& model,
                                                   const Kernel& kernel) {
  const Vector3d position_a = particles.position(a);
  const Vector3f velocity_a = particles.velocity(a);
  const float density_a = particles.density(a);
  const ParticleType type_a = particle_type(particles.kind(a));
  const bool fluid_a = type_a == ParticleType::fluid;
  const bool wall_a = type_a == ParticleType::boundary;
  const float pressure_term_a = particles.pressure_term(a);
  const float sound_speed_a = model.equation_of_state.sound_speed(density_a);
  const float h = model.smoothing_length;

  Vector3f acceleration = {0.0f, 0.0f, 0.0f};
  float density_rate = 0.0f;
  float diffusion_rate = 0.0f;
  float maximum_viscous_rate = 0.0f;
  ShiftingSums shifting;
  const bool wall_cancels_shift = model.shifting.mode == ShiftingMode::nobound;
  // 1 / W(dp), the normalisation of f_ab (with kTensile only).
  float inverse_reference_kernel = 0.0f;
  if constexpr (kTensile)
    inverse_reference_kernel = 1.0f / kernel.value(model.tensile_correction.reference_distance);

  walker.for_each_segment(position_a, [&](std::uint32_t begin, std::uint32_t end,
                                          const Vector3d& shift) {
    const Vector3d shifted_position_a = position_a - shift;
    for (std::uint32_t b = begin; b < end; ++b) {
      const std::uint32_t kind_b = particles.kind(b);
      const bool fluid_b = is_fluid(kind_b);
      if (!fluid_a && !fluid_b) continue;  // solid-solid pairs: no SPH (the DEM's business)
      const Vector3f r_ab = to_float(shifted_position_a - particles.position(b));
      const float distance_squared = squared_norm(r_ab);
      if (distance_squared >= model.support_squared || distance_squared < 1e-18f) continue;
      const float distance = sqrtf(distance_squared);
      const float gradient_factor = kernel.gradient_over_distance(distance);  // grad W = r_ab*f
      const Vector3f velocity_b = particles.velocity(b);
      const float density_b = particles.density(b);
      const float mass_b = fluid_b ? model.fluid_particle_mass : model.boundary_particle_mass;
      const Vector3f v_ab = velocity_a - velocity_b;
      const float velocity_dot_position = dot(v_ab, r_ab);
      const float position_dot_gradient = distance_squared * gradient_factor;
      const float inverse_softened_distance = 1.0f / (distance_squared + model.eta_squared);

      density_rate += mass_b * velocity_dot_position * gradient_factor;
      const float viscous_rate = fabsf(h * velocity_dot_position * inverse_softened_distance);
      maximum_viscous_rate =
          viscous_rate > maximum_viscous_rate ? viscous_rate : maximum_viscous_rate;
      if (wall_a) continue;

      const bool wall_b = particle_type(kind_b) == ParticleType::boundary;
      if constexpr (kShifting) {
        if (fluid_a) {
          add_shifting_pair(shifting, mass_b / density_b, r_ab, gradient_factor,
                            position_dot_gradient);
          if (wall_b && wall_cancels_shift) shifting.blocked = true;
        }
      }

      // Momentum: pressure and viscosity (ViscoBoundFactor between fluid and solid).
      float pair_factor = pressure_term_a + particles.pressure_term(b);
      const bool fluid_pair = fluid_a && fluid_b;
      if constexpr (kTensile) {
        if (fluid_pair) {
          pair_factor += artificial_stress_term(model.tensile_correction.epsilon,
                                                kernel.value(distance) * inverse_reference_kernel,
                                                pressure_term_a, particles.pressure_term(b));
        }
      }
      const float viscosity_scale = fluid_pair ? 1.0f : model.viscosity_boundary_factor;
      if (model.viscosity_treatment == ViscosityTreatment::artificial) {
        if (velocity_dot_position < 0.0f) {  // Monaghan's Pi_ab acts on approaching pairs only
          const float mean_sound_speed =
              0.5f * (sound_speed_a + model.equation_of_state.sound_speed(density_b));
          pair_factor += artificial_viscosity_pi(model.viscosity * viscosity_scale, h,
                                                 velocity_dot_position, inverse_softened_distance,
                                                 mean_sound_speed, 0.5f * (density_a + density_b));
        }
        acceleration -= (mass_b * pair_factor * gradient_factor) * r_ab;
      } else {
        acceleration -= (mass_b * pair_factor * gradient_factor) * r_ab;
        acceleration += laminar_viscosity_factor(model.viscosity * viscosity_scale, mass_b,
                                                 position_dot_gradient, density_a, density_b,
                                                 inverse_softened_distance) *
                        v_ab;
      }

      // Density diffusion between fluid particles and across fluid-body pairs, not across walls:
      // DBC wall densities do not follow the hydrostatic profile (deep wall layers stay at rho0),
      // so diffusing across the wall would pull the fluid next to it off equilibrium
      // (DualSPHysics's DDT2 variant).
      const DensityDiffusionModel& diffusion = model.density_diffusion;
      if (diffusion.type != DensityDiffusion::none && !wall_b) {
        diffusion_rate += diffusion.rate(r_ab, density_a, density_b, model.equation_of_state,
                                         mass_b, position_dot_gradient, inverse_softened_distance);
      }
    }
  });

  ParticleRates rates;
  if (fluid_a) {
    rates.acceleration = acceleration + model.gravity;
  } else if (wall_a) {
    rates.acceleration = {0.0f, 0.0f, 0.0f};
  } else {
    rates.acceleration = acceleration;  // a body particle: the fluid's pull only
  }
  rates.density_rate = density_rate + diffusion_rate;
  rates.maximum_viscous_rate = maximum_viscous_rate;
  rates.shifting = shifting;
  return rates;
}

}  // namespace scree
