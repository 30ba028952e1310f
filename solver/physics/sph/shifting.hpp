// Particle shifting (Lind et al. 2012, J. Comput. Phys. 231:1499, eqs. 11-13; Skillen et al. 2013,
// Comput. Methods Appl. Mech. Eng. 265:163; the weakly-compressible form of Mokos et al. 2017,
// Comput. Part. Mech. 4:125, DualSPHysics's "Shifting" option). After the step's position update
// a fluid particle a moves by
//   delta r_a = ShiftCoef h |u_a| dt f_FS(div r_a) grad C_a,
//   grad C_a  = sum_b (m_b/rho_b) grad_a W_ab         (the particle concentration gradient),
//   div r_a   = -sum_b (m_b/rho_b) r_ab . grad_a W_ab  (2 in 2D, 3 in 3D inside the fluid).
// ShiftCoef is negative (-2, DualSPHysics's sign: the particle moves down the concentration
// gradient, i.e. delta r = -A h |u| dt grad C with Lind's A = 2).
// Free surface (Mokos et al. 2017, sec. 2.4): particles with div r_a < ShiftTFS are not shifted;
// above it the shift is scaled by f_FS = (div r_a - ShiftTFS) / (dimensions - ShiftTFS), so it
// ramps in from the surface (DualSPHysics JSphShifting::RunCpu). ShiftTFS = 0 turns the detection
// off (f_FS = 1).
// Neighbours: `full` sums fluid, wall and body neighbours; `nobound` sums the same but gives no
// shift to a particle that has a wall neighbour (DualSPHysics SHIFT_NoBound: a wall neighbour
// cancels the particle's shift; body neighbours count as DualSPHysics counts floating ones).
// The displacement's length is capped at 0.1 dp (DualSPHysics caps each component at 0.1 dp from
// above only; the cap here is on the length, the same in every direction).
// Density and velocity are not corrected (DualSPHysics's default). Only fluid particles shift.
#pragma once

#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

enum class ShiftingMode : int { none = 0, nobound = 1, full = 2 };

struct ShiftingModel {
  ShiftingMode mode = ShiftingMode::none;
  float coefficient = -2.0f;            // ShiftCoef
  float free_surface_threshold = 0.0f;  // ShiftTFS (0: no free-surface detection)
  float interior_divergence = 3.0f;     // div r inside the fluid: the number of dimensions
  float maximum_distance = 0.0f;        // cap on |delta r|: 0.1 dp
};

// The sums of one fluid particle, accumulated over its neighbours in the interaction pass.
struct ShiftingSums {
  Vector3f concentration_gradient = {0.0f, 0.0f, 0.0f};  // grad C_a
  float position_divergence = 0.0f;                      // div r_a
  bool blocked = false;                                  // nobound: a wall neighbour
};

// One neighbour's terms of grad C_a and div r_a: `volume_b` = m_b / rho_b,
// grad_a W_ab = gradient_factor r_ab and `position_dot_gradient` = r_ab . grad_a W_ab.
struct ShiftingPairTerms {
  Vector3f concentration_gradient;  // V_b grad_a W_ab
  float position_divergence;        // -V_b r_ab . grad_a W_ab
};
SCREE_HOSTDEVICE SCREE_FORCEINLINE ShiftingPairTerms shifting_pair_terms(
    float volume_b, const Vector3f& r_ab, float gradient_factor, float position_dot_gradient) {
  return {(volume_b * gradient_factor) * r_ab, -(volume_b * position_dot_gradient)};
}

// The shift velocity s_a = ShiftCoef h |u_a| f_FS grad C_a (m/s): delta r_a = s_a dt before the
// cap. Linear in dt, so a backend may compute it in the interaction pass, before dt is known.
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3f shifting_velocity(const ShiftingModel& model,
                                                              float smoothing_length,
                                                              const ShiftingSums& sums,
                                                              const Vector3f& velocity) {
  const Vector3f zero = {0.0f, 0.0f, 0.0f};
  if (sums.blocked) return zero;
  float factor = model.coefficient * smoothing_length * norm(velocity);
  const float threshold = model.free_surface_threshold;
  if (threshold > 0.0f) {
    if (sums.position_divergence < threshold) return zero;
    factor *= (sums.position_divergence - threshold) / (model.interior_divergence - threshold);
  }
  return factor * sums.concentration_gradient;
}

// delta r_a = s_a dt, its length capped at `maximum_distance`.
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d shifting_displacement(const ShiftingModel& model,
                                                                  const Vector3f& shift_velocity,
                                                                  double dt) {
  Vector3f displacement = static_cast<float>(dt) * shift_velocity;
  const float length = norm(displacement);
  if (length > model.maximum_distance) displacement *= model.maximum_distance / length;
  return to_double(displacement);
}

}  // namespace scree
