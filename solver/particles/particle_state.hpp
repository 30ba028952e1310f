// Host-side particle storage (structure of arrays), the form in which particles enter and leave a
// backend and are written to frames. Backends keep their own working copies.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/physics/vector3.hpp"

namespace scree {

struct ParticleState {
  std::vector<std::uint32_t> id;
  std::vector<std::uint32_t> kind;  // particle_kind.hpp
  std::vector<Vector3d> position;
  std::vector<Vector3f> velocity;
  std::vector<float> density;
  // Verlet only: v^{n-1} and rho^{n-1}.
  std::vector<Vector3f> previous_velocity;
  std::vector<float> previous_density;

  std::size_t size() const { return id.size(); }
  void resize(std::size_t count, bool with_previous) {
    id.resize(count);
    kind.resize(count);
    position.resize(count);
    velocity.resize(count);
    density.resize(count);
    previous_velocity.resize(with_previous ? count : 0);
    previous_density.resize(with_previous ? count : 0);
  }
};

// A particle removed from the run (left the domain or reached a non-physical density).
struct LostParticle {
  std::uint32_t id = 0;
  Vector3d position{};
  Vector3f velocity{};
  float density = 0.0f;
  double time = 0.0;
  enum class Reason { left_domain, density_out_of_range } reason = Reason::left_domain;
};

}  // namespace scree
