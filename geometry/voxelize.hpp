// Voxelization of a closed mesh onto the global particle lattice with OpenVDB (OpenVDB stays
// in voxelize.cpp).
//
// Method: tools::meshToSignedDistanceField gives a narrow-band signed distance field on a grid
// whose voxel centres are exactly the lattice points; tools::sdfInteriorMask marks phi < 0,
// including the interior beyond the band stored as active tiles, and
// Tree::voxelizeActiveTiles expands those tiles (iterating the band's voxels alone would miss
// the interior). A lattice point is inside the body when phi(point) < 0.
//
// Leak guard. A leak (an opening wider than a voxel, or a sign-propagation failure) flips the
// sign of a whole connected region, so it shows as a wrong enclosed volume. Comparing the raw
// point count N dp³ with the mesh volume cannot tell a leak from honest discretization: the
// count of a round body fluctuates with its offset on the lattice (the Gauss circle/sphere
// lattice-point problem: measured up to 14 % at 5 particles across, 2–3 % at 10), and a face
// parallel to a lattice plane moves it by up to (face area) dp / 2; the slack needed,
// ~area·dp/2, is as large as the volume of a small body and would hide leaks. Instead the guard
// compares the mesh volume with the level-set volume of the same sign field,
//   V_ls = dp³ Σ_points H(−phi/dp) − M dp²/12,   H(x) = clamp(x + 1/2, 0, 1),
// the smeared-Heaviside volume (Osher & Fedkiw, "Level Set Methods and Dynamic Implicit
// Surfaces", 2003, §1.5) with a one-cell ramp, which is exact for a plane at any offset and
// tilt, minus its leading bias: integrating the ramp against the offset-surface area
// A(s) = A + 2 M s + O(s²) (Steiner) gives + M dp²/12, with M the integrated mean curvature
// (mesh_curvature.hpp). What remains is a higher-order term at sharp edges (inner and outer
// offsets of an edge differ) and sampling noise, measured at most 0.8 % (spheres) and 2.4 %
// (cylinders, rotated cubes) at 5 particles across, 0.2–0.8 % at 8. Any leak changes V_ls by
// the volume of the region whose sign flipped. The tolerance is
//   VoxelizeOptions::volume_tolerance (default 2 %) + (dp / smallest bounding-box extent)²,
// the second term covering the edge residual at coarse resolution (4 % at 5 particles across,
// 0.25 % at 20). The raw count volume is reported beside it.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/lattice.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh.hpp"

namespace scree::geometry {

enum class FillMode {
  solid,        ///< every lattice point inside the surface
  inner_shell,  ///< points inside, at depth < layers dp below the surface (body shells)
  outer_shell,  ///< points outside, at distance < layers dp from the surface (walls)
};

struct VoxelizeOptions {
  FillMode mode = FillMode::solid;
  int layers = 1;                  ///< shell thickness in particle layers (shell modes)
  double volume_tolerance = 0.02;  ///< leak guard: |V_ls − V_mesh| / V_mesh allowed
  /// Bodies (solid and inner_shell modes): moment-match the solid to the mesh's volume, centre
  /// and inertia (moment_matching.hpp) by adding or removing lattice points within dp/2 of the
  /// surface; the selection and solid_properties are then those of the matched solid.
  bool match_moments = false;
};

struct VoxelizeResult {
  std::vector<LatticeIndex> indices;        ///< selected lattice points
  std::vector<Eigen::Vector3d> positions;   ///< origin + (index + 0.5) dp, same order
  std::size_t interior_count = 0;           ///< points inside the surface (all modes)
  std::size_t points_added = 0;             ///< match_moments: outside points taken into the solid
  std::size_t points_removed = 0;           ///< match_moments: inside points left out of the solid
  std::vector<LatticeIndex> added_indices;  ///< match_moments: those outside points
  /// Mass properties of the full solid's particles (all interior points, for solid and
  /// inner_shell modes; left zero for outer_shell, i.e. walls), at unit density: point masses
  /// dp³, as lattice_mass_properties gives for the solid fill. Scale with with_density().
  MassProperties solid_properties;
  double mesh_volume = 0.0;               ///< m³, from the mesh (divergence theorem)
  double count_volume = 0.0;              ///< interior_count dp³
  double level_set_volume = 0.0;          ///< V_ls above, m³
  double volume_tolerance = 0.0;          ///< the tolerance the guard applied
  double level_set_relative_error = 0.0;  ///< |V_ls − V_mesh| / V_mesh (the guard's measure)
  double count_relative_error = 0.0;      ///< |count_volume − V_mesh| / V_mesh (reported)
  // Wall-clock seconds per phase, for benchmarks.
  double seconds_level_set = 0.0;      ///< meshToSignedDistanceField
  double seconds_interior_mask = 0.0;  ///< sdfInteriorMask, counts, level-set volume
  double seconds_points = 0.0;         ///< voxelizeActiveTiles and the point list
};

/// Voxelizes a closed, outward-oriented mesh (see repair_mesh) onto `lattice`. Throws
/// std::runtime_error naming `name` when the leak guard fails or the mesh encloses no
/// lattice point, std::invalid_argument for bad options.
VoxelizeResult voxelize_mesh(const Mesh& mesh, const Lattice& lattice,
                             const VoxelizeOptions& options = {}, const std::string& name = "mesh");

/// The complement test for "void" meshes (cutting fluid away): for each lattice index, whether
/// its point lies inside the closed mesh. Same level set and leak guard as voxelize_mesh.
std::vector<bool> lattice_points_inside(const Mesh& mesh, const Lattice& lattice,
                                        const std::vector<LatticeIndex>& indices,
                                        double volume_tolerance = 0.02,
                                        const std::string& name = "mesh");

}  // namespace scree::geometry
