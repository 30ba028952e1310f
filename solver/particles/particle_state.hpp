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

// The particles whose flag is zero, in order: a backend's state without the particles it has
// flagged for removal (they leave at the next sort), so that frames and restarts never hold them.
inline ParticleState without_flagged(const ParticleState& state,
                                     const std::vector<std::uint8_t>& flags) {
  ParticleState kept;
  const bool with_previous = !state.previous_velocity.empty();
  kept.resize(0, with_previous);
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (flags[i] != 0) continue;
    kept.id.push_back(state.id[i]);
    kept.kind.push_back(state.kind[i]);
    kept.position.push_back(state.position[i]);
    kept.velocity.push_back(state.velocity[i]);
    kept.density.push_back(state.density[i]);
    if (with_previous) {
      kept.previous_velocity.push_back(state.previous_velocity[i]);
      kept.previous_density.push_back(state.previous_density[i]);
    }
  }
  return kept;
}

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
