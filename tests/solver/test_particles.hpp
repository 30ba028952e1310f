// Small cases built in memory for the solver tests.
#pragma once

#include <cstdint>

#include "solver/io/case_parameters.hpp"
#include "solver/particles/particle_state.hpp"

namespace scree::testing {

// Parameters of a fluid box [0, length]^dimensions (y = 0 in 2D) with dp, h = 2 dp, no gravity.
io::CaseParameters box_parameters(int dimensions, double length, double dp, bool periodic);

// Fluid on the lattice (i + 1/2) dp filling the box, with a deterministic velocity perturbation.
ParticleState lattice_fluid(const io::CaseParameters& parameters, double velocity_amplitude,
                            std::uint32_t seed);

// Deterministic uniform numbers in [0, 1) (SplitMix64), the same on every platform.
double uniform_number(std::uint64_t& state);

}  // namespace scree::testing
