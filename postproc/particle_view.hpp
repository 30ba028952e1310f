// Typed, non-owning views of the particle fields of a frame (no copies of 10 M-particle arrays).
// position and kind are required; velocity, density, pressure and id are optional (nullptr when
// the frame lacks them, as the initial particles.bin of a case has no pressure).
#pragma once

#include <cstdint>
#include <string>

#include "solver/io/frame.hpp"

namespace scree::postproc {

struct ParticleView {
  std::uint64_t count = 0;
  const double* position = nullptr;     // x y z per particle (m)
  const std::uint32_t* kind = nullptr;  // solver/physics/particle_kind.hpp
  const float* velocity = nullptr;      // vx vy vz (m/s)
  const float* density = nullptr;       // kg/m3
  const float* pressure = nullptr;      // Pa
  const std::uint32_t* id = nullptr;
};

// Views into `frame` (which must outlive the view). Throws io::FrameError naming `source` when a
// field has the wrong type or component count, or position/kind are missing.
ParticleView make_particle_view(const io::Frame& frame, const std::string& source);

}  // namespace scree::postproc
