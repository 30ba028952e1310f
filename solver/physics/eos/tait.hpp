// Tait equation of state for weakly-compressible SPH (Monaghan 1994, J. Comput. Phys. 110:399;
// Batchelor 1967): P = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma,
// sound speed c(rho) = c0 (rho/rho0)^((gamma-1)/2).
#pragma once

#include <cmath>

#include "solver/physics/host_device.hpp"

namespace scree {

// What a caller knows of gamma at compile time: `seven` drops the general powf branch, so that a
// loop over pairs can be vectorised (the CPU backend's pair loop); `any` tests gamma_is_seven.
enum class TaitExponent : int { any = 0, seven = 1 };

struct TaitEquationOfState {
  float reference_density;  // rho0
  float gamma;
  float b_coefficient;          // B
  float reference_sound_speed;  // c0
  float inverse_reference_density;
  bool gamma_is_seven;

  static TaitEquationOfState make(float rho0, float gamma, float c0) {
    TaitEquationOfState eos;
    eos.reference_density = rho0;
    eos.gamma = gamma;
    eos.reference_sound_speed = c0;
    eos.b_coefficient = c0 * c0 * rho0 / gamma;
    eos.inverse_reference_density = 1.0f / rho0;
    eos.gamma_is_seven = gamma == 7.0f;
    return eos;
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE float pressure(float density) const {
    const float ratio = density * inverse_reference_density;
    if (gamma_is_seven) {
      const float ratio2 = ratio * ratio;
      const float ratio3 = ratio2 * ratio;
      return b_coefficient * (ratio3 * ratio3 * ratio - 1.0f);
    }
    return b_coefficient * (powf(ratio, gamma) - 1.0f);
  }

  // P / rho^2, the pressure term of the momentum equation (fluid_pair_terms), which both backends
  // store per particle before an interaction pass.
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float pressure_term(float density) const {
    return pressure(density) / (density * density);
  }

  template <TaitExponent kExponent = TaitExponent::any>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float sound_speed(float density) const {
    const float ratio = density * inverse_reference_density;
    if (kExponent == TaitExponent::seven || gamma_is_seven) {
      const float ratio2 = ratio * ratio;
      return reference_sound_speed * ratio2 * ratio;
    }
    return reference_sound_speed * powf(ratio, 0.5f * (gamma - 1.0f));
  }

  // c(rho)^2 = c0^2 (rho/rho0)^(gamma-1) = dP/drho.
  template <TaitExponent kExponent = TaitExponent::any>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float sound_speed_squared(float density) const {
    const float ratio = density * inverse_reference_density;
    if (kExponent == TaitExponent::seven || gamma_is_seven) {
      const float ratio2 = ratio * ratio;
      return reference_sound_speed * reference_sound_speed * ratio2 * ratio2 * ratio2;
    }
    return reference_sound_speed * reference_sound_speed * powf(ratio, gamma - 1.0f);
  }

  // Inverse: the density that gives `pressure_value` (for hydrostatic initial states).
  SCREE_HOSTDEVICE float density_from_pressure(float pressure_value) const {
    return reference_density * powf(1.0f + pressure_value / b_coefficient, 1.0f / gamma);
  }
};

}  // namespace scree
