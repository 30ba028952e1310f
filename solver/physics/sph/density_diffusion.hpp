// Density diffusion ("delta-SPH") terms added to the continuity equation of fluid particle a:
//   D_a = -2 delta h c0 sum_b (rho_b - rho_a - rho^H_ba) (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) m_b/rho_b
// Molteni & Colagrossi (2009, Comput. Phys. Commun. 180:861): rho^H_ba = 0.
// Fourtakas et al. (2019, Comput. Fluids 190:346, eq. 12): the hydrostatic part is removed,
//   rho^H_ba = rho^H_b - rho^H_a = rho0 ((1 + x)^(1/gamma) - 1),  x = -rho0 (g . r_ab) / B,
// evaluated here by its second-order expansion x/gamma + (1/gamma)(1/gamma - 1) x^2/2, whose error
// (order x^3, x < 1e-2 within a kernel support) is below float round-off.
#pragma once

#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

enum class DensityDiffusion : int { none = 0, molteni = 1, fourtakas = 2 };

struct DensityDiffusionModel {
  DensityDiffusion type = DensityDiffusion::none;
  float coefficient = 0.0f;          // 2 delta h c0
  float hydrostatic_factor = 0.0f;   // -rho0 / B, multiplies g . r_ab
  float inverse_gamma = 1.0f / 7.0f;
  float reference_density = 1000.0f;
  Vector3f gravity = {0.0f, 0.0f, -9.81f};

  // Hydrostatic density difference rho^H_b - rho^H_a for the pair (Fourtakas 2019).
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float hydrostatic_difference(const Vector3f& r_ab) const {
    const float x = hydrostatic_factor * dot(gravity, r_ab);
    return reference_density * x * inverse_gamma * (1.0f + 0.5f * (inverse_gamma - 1.0f) * x);
  }

  // The pair's contribution to D_a; `position_dot_gradient` is r_ab . grad_a W_ab.
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float rate(const Vector3f& r_ab, float density_a,
                                                float density_b, float neighbour_mass,
                                                float position_dot_gradient,
                                                float distance_squared, float eta_squared) const {
    float difference = density_b - density_a;
    if (type == DensityDiffusion::fourtakas) difference -= hydrostatic_difference(r_ab);
    return -coefficient * difference * position_dot_gradient / (distance_squared + eta_squared) *
           neighbour_mass / density_b;
  }
};

}  // namespace scree
