// Laminar viscosity (Lo & Shao 2002, Appl. Ocean Res. 24:275, eq. 7; Morris et al. 1997):
//   (dv_a/dt)_visc = sum_b m_b 4 nu0 (r_ab . grad_a W_ab) / ((rho_a + rho_b)(r_ab^2 + eta^2)) v_ab.
// Returns the scalar factor multiplying v_ab for one pair.
#pragma once

#include "solver/physics/host_device.hpp"

namespace scree {

SCREE_HOSTDEVICE SCREE_FORCEINLINE float laminar_viscosity_factor(float kinematic_viscosity,
                                                                  float neighbour_mass,
                                                                  float position_dot_gradient,
                                                                  float density_a, float density_b,
                                                                  float inverse_softened_distance) {
  // inverse_softened_distance = 1 / (r_ab^2 + eta^2)
  return neighbour_mass * 4.0f * kinematic_viscosity * position_dot_gradient *
         inverse_softened_distance / (density_a + density_b);
}

}  // namespace scree
