// Integrated mean curvature of a closed, oriented polyhedral surface,
//   M = ∫ H dA = 1/2 Σ_edges length_e θ_e,
// with θ_e the signed exterior dihedral angle at edge e (positive where the surface is convex),
// the polyhedral form of the Steiner formula's mean-width term: the area of the surface offset
// by s is A(s) = A + 2 M s + O(s²) (J. Steiner 1840; e.g. Sullivan, "Curvatures of smooth and
// discrete surfaces", 2008, §4). The voxelizer's leak guard uses it to remove the second-order
// bias M dp²/12 of the level-set volume.
#pragma once

#include "geometry/mesh.hpp"

namespace scree::geometry {

/// M in m (for a sphere of radius R, 4 π R). Edges without exactly two faces are skipped.
double integrated_mean_curvature(const Mesh& mesh);

}  // namespace scree::geometry
