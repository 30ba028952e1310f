// Outward surface normals of the wall particles, for the DEM's flat wall tiles (dem_contacts.hpp).
// Walls are fixed, so this runs once at load: n_j = -sum_k (r_k - r_j) w(|r_jk|) over the wall
// particles k within 1.5 dp, normalised (a colour-function gradient, as in Brackbill et al. 1992,
// with a support short enough that a face's normal only bends at its edge). Particles whose sum is
// small (inside a wall of three or more layers: neighbours on every side) get a zero normal: no
// body reaches them.
#pragma once

#include <array>
#include <vector>

#include "solver/physics/vector3.hpp"

namespace scree::bodies {

// `positions` of the wall particles (index = wall id); periodic axes wrap neighbour offsets over
// [domain_min, domain_max).
std::vector<Vector3f> compute_wall_normals(const std::vector<Vector3d>& positions, double dp,
                                           const Vector3d& domain_min, const Vector3d& domain_max,
                                           const std::array<bool, 3>& periodic);

}  // namespace scree::bodies
