// Monaghan artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543, eq. 4.1):
//   Pi_ab = -alpha cbar_ab mu_ab / rhobar_ab   if v_ab . r_ab < 0, else 0,
//   mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2),   eta^2 = 0.01 h^2.
// The momentum equation adds -m_b Pi_ab grad_a W_ab.
#pragma once

#include "solver/physics/host_device.hpp"

namespace scree {

// `inverse_softened_distance` is 1 / (r_ab^2 + eta^2).
SCREE_HOSTDEVICE SCREE_FORCEINLINE float artificial_viscosity_pi(float alpha, float h,
                                                                 float velocity_dot_position,
                                                                 float inverse_softened_distance,
                                                                 float mean_sound_speed,
                                                                 float mean_density) {
  if (velocity_dot_position >= 0.0f) return 0.0f;
  const float mu = h * velocity_dot_position * inverse_softened_distance;
  return -alpha * mean_sound_speed * mu / mean_density;
}

}  // namespace scree
