// Verlet scheme (Verlet 1967; DualSPHysics, Crespo et al. 2015, eqs. 18-20):
//   v^{n+1} = v^{n-1} + 2 dt a^n,  rho^{n+1} = rho^{n-1} + 2 dt D^n,  r^{n+1} = r^n + dt v^n +
//   dt^2/2 a^n;
// every VerletSteps steps the first two use (v^n, rho^n, dt) instead, which decouples the
// odd and even sequences.
#pragma once

#include "solver/integrators/symplectic.hpp"

namespace scree {

// `previous` holds v^{n-1}, rho^{n-1}; on return the caller stores `current` there.
SCREE_HOSTDEVICE SCREE_FORCEINLINE ParticleSnapshot
verlet_update(const ParticleSnapshot& current, const Vector3f& previous_velocity,
              float previous_density, const Vector3f& acceleration, float density_rate, double dt,
              bool decoupling_step, bool moves, float reference_density) {
  ParticleSnapshot next;
  const float step = static_cast<float>(dt);
  if (decoupling_step) {
    next.density = current.density + step * density_rate;
  } else {
    next.density = previous_density + 2.0f * step * density_rate;
  }
  if (moves) {
    next.position = current.position + dt * to_double(current.velocity) +
                    (0.5 * dt * dt) * to_double(acceleration);
    next.velocity = decoupling_step ? current.velocity + step * acceleration
                                    : previous_velocity + (2.0f * step) * acceleration;
  } else {
    next.position = current.position;
    next.velocity = current.velocity;
    if (next.density < reference_density) next.density = reference_density;
  }
  return next;
}

}  // namespace scree
