// Symplectic position-Verlet scheme (Leimkuhler et al. 1996; as in DualSPHysics, Crespo et al.
// 2015, Comput. Phys. Commun. 187:204, eqs. 21-23). Per particle, second order in time:
//   predictor:  r^{n+1/2} = r^n + dt/2 v^n,  v^{n+1/2} = v^n + dt/2 a^n,  rho^{n+1/2} = rho^n +
//   dt/2 D^n corrector:  v^{n+1} = v^n + dt a^{n+1/2},  r^{n+1} = r^n + dt (v^{n+1} + v^n)/2,
//               rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(D^{n+1/2}/rho^{n+1/2}) dt.
// Boundary particles keep position and velocity; their density is clamped at rho0 from below
// (DBC: a wall never pulls fluid in).
#pragma once

#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

struct ParticleSnapshot {
  Vector3d position;
  Vector3f velocity;
  float density;
};

SCREE_HOSTDEVICE SCREE_FORCEINLINE ParticleSnapshot
symplectic_predictor(const ParticleSnapshot& start, const Vector3f& acceleration,
                     float density_rate, double dt, bool moves, float reference_density) {
  ParticleSnapshot half;
  const float half_dt = static_cast<float>(0.5 * dt);
  half.density = start.density + half_dt * density_rate;
  if (moves) {
    half.position = start.position + (0.5 * dt) * to_double(start.velocity);
    half.velocity = start.velocity + half_dt * acceleration;
  } else {
    half.position = start.position;
    half.velocity = start.velocity;
    if (half.density < reference_density) half.density = reference_density;
  }
  return half;
}

SCREE_HOSTDEVICE SCREE_FORCEINLINE ParticleSnapshot symplectic_corrector(
    const ParticleSnapshot& start, float half_density, const Vector3f& acceleration,
    float density_rate, double dt, bool moves, float reference_density) {
  ParticleSnapshot end;
  const float epsilon = -(density_rate / half_density) * static_cast<float>(dt);
  end.density = start.density * (2.0f - epsilon) / (2.0f + epsilon);
  if (moves) {
    end.velocity = start.velocity + static_cast<float>(dt) * acceleration;
    end.position = start.position + (0.5 * dt) * to_double(start.velocity + end.velocity);
  } else {
    end.position = start.position;
    end.velocity = start.velocity;
    if (end.density < reference_density) end.density = reference_density;
  }
  return end;
}

}  // namespace scree
