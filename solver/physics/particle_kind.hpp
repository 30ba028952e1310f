// What a particle is: fluid, boundary (fixed walls, DBC) or part of a rigid body.
// Stored per particle as a uint32: the low 8 bits the type, the upper 24 bits the body index.
#pragma once

#include <cstdint>

#include "solver/physics/host_device.hpp"

namespace scree {

enum class ParticleType : std::uint32_t { fluid = 0, boundary = 1, body = 2 };

SCREE_HOSTDEVICE inline ParticleType particle_type(std::uint32_t kind) {
  return static_cast<ParticleType>(kind & 0xffu);
}
SCREE_HOSTDEVICE inline std::uint32_t particle_body_index(std::uint32_t kind) {
  return kind >> 8;
}
SCREE_HOSTDEVICE inline std::uint32_t make_particle_kind(ParticleType type,
                                                         std::uint32_t body_index = 0) {
  return static_cast<std::uint32_t>(type) | (body_index << 8);
}
SCREE_HOSTDEVICE inline bool is_fluid(std::uint32_t kind) {
  return particle_type(kind) == ParticleType::fluid;
}

}  // namespace scree
