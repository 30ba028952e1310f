// Monaghan's artificial stress against the tensile instability (Monaghan 2000, J. Comput. Phys.
// 159:290; for fluids as in Gray, Monaghan & Swift 2001, Comput. Methods Appl. Mech. Engrg.
// 190:6641). The pressure term of a fluid-fluid pair in the momentum equation gets
//   P_a/rho_a^2 + P_b/rho_b^2  ->  P_a/rho_a^2 + P_b/rho_b^2 + f_ab^n (R_a + R_b),
//   f_ab = W(r_ab) / W(dp),  n = 4,
//   R_a  = epsilon |P_a| / rho_a^2 where P_a < 0, 0 otherwise,
// an extra repulsion between close particles under tension that grows as they approach (f_ab = 1
// at the lattice spacing, f_ab^4 -> (W(0)/W(dp))^4 as r -> 0). epsilon is TensileCorrection (0:
// off); 0.2 is the value used for negative pressure in fluids (Monaghan 2000; also PySPH's
// MomentumEquation, which adds R_a = 0.01 P_a/rho_a^2 for positive pressure, not done here). The
// term is symmetric in a and b, so it keeps the pair forces antisymmetric and the momentum
// conserved.
// Fluid-fluid pairs only: fluid-wall and fluid-body pairs keep the plain pressure term (DBC
// walls and body particles carry a density of their own, not a fluid stress; DualSPHysics has no
// such term at all), so body loads are unchanged.
#pragma once

#include "solver/physics/host_device.hpp"

namespace scree {

struct TensileCorrectionModel {
  float epsilon = 0.0f;             // TensileCorrection (0: off)
  float reference_distance = 0.0f;  // dp, where f_ab = 1
};

// R_a = epsilon |P_a| / rho_a^2 for P_a < 0, from `pressure_term` = P_a / rho_a^2.
SCREE_HOSTDEVICE SCREE_FORCEINLINE float tensile_stress(float epsilon, float pressure_term) {
  return pressure_term < 0.0f ? -epsilon * pressure_term : 0.0f;
}

// f_ab^4 (R_a + R_b), with `kernel_ratio` = f_ab = W(r_ab) / W(dp).
SCREE_HOSTDEVICE SCREE_FORCEINLINE float artificial_stress_term(float epsilon, float kernel_ratio,
                                                                float pressure_term_a,
                                                                float pressure_term_b) {
  const float stress =
      tensile_stress(epsilon, pressure_term_a) + tensile_stress(epsilon, pressure_term_b);
  const float ratio_squared = kernel_ratio * kernel_ratio;
  return ratio_squared * ratio_squared * stress;
}

}  // namespace scree
