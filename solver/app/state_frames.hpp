// Conversion between the particles in memory and frame files.
#pragma once

#include "solver/backend/solver_settings.hpp"
#include "solver/io/frame.hpp"
#include "solver/particles/particle_state.hpp"

namespace scree {

// Fields: id, kind, position, velocity, density, pressure (from the EOS, for postproc), and for
// Verlet the previous velocity and density (needed to restart exactly).
io::Frame frame_from_state(const ParticleState& state, const SolverSettings& settings);
// Reads id, kind, position, velocity, density (+ previous_* when present).
ParticleState state_from_frame(const io::Frame& frame);

}  // namespace scree
