// The outer layers of a body made of lattice points: what a shell body keeps of a solid one.
// A point is in the shell of `layers` layers when some lattice point outside the set lies within
// `layers` spacings of it (Euclidean, in lattice units): layers = 1 keeps the points with a face
// neighbour outside, and each further layer one spacing deeper. The fluid sees a body particle
// only within the kernel support 2h of it, so a shell of 2h/dp layers interacts with the fluid as
// the solid does (Canelas et al. 2016 model bodies so; DualSPHysics fills floating bodies the
// same way), and the body's mass and inertia stay those of the solid (bodies.txt particles.*).
#pragma once

#include <cstdint>
#include <vector>

namespace scree::gencase {

// `keys`: sorted lattice keys (lattice.hpp) of a solid. Returns the sorted keys of its shell.
// In 2D cases (dimensions 2) the lattice has one y plane, and only x-z neighbours count.
std::vector<std::uint64_t> lattice_shell(const std::vector<std::uint64_t>& keys, int layers,
                                         int dimensions);

}  // namespace scree::gencase
