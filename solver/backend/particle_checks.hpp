// Per-particle checks after an update, shared by both backends: periodic wrap, removal of
// particles that left the domain or reached a non-physical density (DualSPHysics's
// RhopOutMin/RhopOutMax), and detection of non-finite states.
#pragma once

#include <math.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "solver/backend/solver_settings.hpp"
#include "solver/particles/particle_state.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

enum class ParticleStatus : std::uint8_t {
  ok = 0,
  left_domain = 1,
  density_out_of_range = 2,
  non_finite = 3
};

struct ParticleLimits {
  Vector3d domain_min;
  Vector3d domain_max;
  bool periodic[3];
  float density_min;
  float density_max;
};

inline ParticleLimits make_particle_limits(const SolverSettings& settings) {
  ParticleLimits limits;
  limits.domain_min = settings.domain_min;
  limits.domain_max = settings.domain_max;
  for (int axis = 0; axis < 3; ++axis) limits.periodic[axis] = settings.periodic[axis];
  limits.density_min = static_cast<float>(settings.rhop_out_min);
  limits.density_max = static_cast<float>(settings.rhop_out_max);
  if (settings.dimensions == 2) {  // the x-z plane: y is not a domain axis
    limits.domain_min.y = -1e300;
    limits.domain_max.y = 1e300;
  }
  return limits;
}

SCREE_HOSTDEVICE SCREE_FORCEINLINE bool wrap_or_check_axis(double& coordinate, double minimum,
                                                           double maximum, bool periodic) {
  if (coordinate >= minimum && coordinate < maximum) return true;
  if (!periodic) return false;
  const double length = maximum - minimum;
  coordinate -= length * floor((coordinate - minimum) / length);
  return true;
}

// Wraps `position` on periodic axes and classifies the particle.
SCREE_HOSTDEVICE SCREE_FORCEINLINE ParticleStatus check_particle(const ParticleLimits& limits,
                                                                 std::uint32_t kind,
                                                                 Vector3d& position,
                                                                 const Vector3f& velocity,
                                                                 float density) {
  if (!isfinite(position.x) || !isfinite(position.y) || !isfinite(position.z) ||
      !isfinite(velocity.x) || !isfinite(velocity.y) || !isfinite(velocity.z) ||
      !isfinite(density)) {
    return ParticleStatus::non_finite;
  }
  if (!is_fluid(kind)) return ParticleStatus::ok;  // walls do not move
  const bool inside =
      wrap_or_check_axis(position.x, limits.domain_min.x, limits.domain_max.x, limits.periodic[0]) &
      wrap_or_check_axis(position.y, limits.domain_min.y, limits.domain_max.y, limits.periodic[1]) &
      wrap_or_check_axis(position.z, limits.domain_min.z, limits.domain_max.z, limits.periodic[2]);
  if (!inside) return ParticleStatus::left_domain;
  if (density < limits.density_min || density > limits.density_max)
    return ParticleStatus::density_out_of_range;
  return ParticleStatus::ok;
}

// The record of a particle removed with `status` (left_domain or density_out_of_range).
inline LostParticle make_lost_particle(std::uint32_t id, const Vector3d& position,
                                       const Vector3f& velocity, float density, double time,
                                       std::uint32_t status) {
  LostParticle lost;
  lost.id = id;
  lost.position = position;
  lost.velocity = velocity;
  lost.density = density;
  lost.time = time;
  lost.reason = status == static_cast<std::uint32_t>(ParticleStatus::left_domain)
                    ? LostParticle::Reason::left_domain
                    : LostParticle::Reason::density_out_of_range;
  return lost;
}

inline std::string describe_non_finite(const Vector3d& position, const Vector3f& velocity,
                                       float density) {
  auto bad = [](double value) { return !std::isfinite(value); };
  std::string what;
  if (bad(position.x) || bad(position.y) || bad(position.z)) what += "position ";
  if (bad(velocity.x) || bad(velocity.y) || bad(velocity.z)) what += "velocity ";
  if (bad(density)) what += "density ";
  return what + "became NaN/Inf";
}

}  // namespace scree
