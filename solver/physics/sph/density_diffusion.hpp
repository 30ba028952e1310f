// Density diffusion ("delta-SPH") terms added to the continuity equation of fluid particle a:
//   D_a = -2 delta h c0 sum_b (rho_b - rho_a - rho^H_ba) (r_ab . grad_a W_ab) / (r_ab^2 + eta^2)
//   m_b/rho_b
// Molteni & Colagrossi (2009, Comput. Phys. Commun. 180:861): rho^H_ba = 0.
// Fourtakas et al. (2019, Comput. Fluids 190:346, eq. 12): the hydrostatic part is removed,
//   rho^H_ba = rho^H_b - rho^H_a.
// Fourtakas evaluates it as rho0 ((1 + rho0 |g| z_ab / B)^(1/gamma) - 1), the hydrostatic profile
// linearised about the free surface; at depth (rho > rho0) that over-predicts the density
// gradient by (rho/rho0)^(gamma-1) (5 % at 1 % compression), and the residual drives a steady
// circulation in a still tank. Scree linearises about the pair instead:
//   rho^H_ba = -rhobar (g . r_ab) / c(rhobar)^2,   rhobar = (rho_a + rho_b)/2,
// the exact Tait hydrostatic gradient d rho/dz = -rho g_z / c^2 at the pair's density.
#pragma once

#include "solver/physics/eos/tait.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

enum class DensityDiffusion : int { none = 0, molteni = 1, fourtakas = 2 };

struct DensityDiffusionModel {
  DensityDiffusion type = DensityDiffusion::none;
  float coefficient = 0.0f;  // 2 delta h c0
  Vector3f gravity = {0.0f, 0.0f, -9.81f};

  // Hydrostatic density difference rho^H_b - rho^H_a for the pair; `sound_speed_squared` is
  // c(rhobar)^2 from the equation of state.
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float hydrostatic_difference(const Vector3f& r_ab,
                                                                  float mean_density,
                                                                  float sound_speed_squared) const {
    return -mean_density * dot(gravity, r_ab) / sound_speed_squared;
  }

  // The pair's contribution to D_a; `position_dot_gradient` is r_ab . grad_a W_ab and
  // `inverse_softened_distance` is 1 / (r_ab^2 + eta^2).
  template <TaitExponent kExponent = TaitExponent::any>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float rate(const Vector3f& r_ab, float density_a,
                                                float density_b,
                                                const TaitEquationOfState& equation_of_state,
                                                float neighbour_mass, float position_dot_gradient,
                                                float inverse_softened_distance) const {
    float difference = density_b - density_a;
    if (type == DensityDiffusion::fourtakas) {
      const float mean_density = 0.5f * (density_a + density_b);
      difference -= hydrostatic_difference(
          r_ab, mean_density, equation_of_state.sound_speed_squared<kExponent>(mean_density));
    }
    return -coefficient * difference * position_dot_gradient * inverse_softened_distance *
           neighbour_mass / density_b;
  }
};

}  // namespace scree
