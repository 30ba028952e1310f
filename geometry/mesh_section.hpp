// A closed mesh in a 2D case: its section by the plane y = 0 (the x-z plane of 2D cases), the
// 2D lattice points inside the section or in wall layers about it, and the mass properties of
// the section per unit depth.
//
// Section. slice_mesh_at_y cuts the placed mesh with CGAL::Polygon_mesh_slicer (CGAL stays in
// mesh_slice.cpp); a closed, outward-oriented mesh gives closed polylines, stored as polygons
// in (x, z) without the repeated end point. The inside of the section is the even-odd rule
// over all polygons (a point is inside when a ray from it crosses the polygons an odd number
// of times), so holes (a hollow body, a ring) need no orientation.
//
// 2D lattice. A 2D case's particles sit at (x, y, z) = ((i + 1/2) dp, 0, (k + 1/2) dp) with
// lattice index (i, 0, k) (gencase/lattice.hpp). Rows of constant k are classified by a
// scanline: the crossings of the row with the polygon edges (half-open rule: an edge counts
// when z lies in [min z, max z) of the edge) sorted along x, inside between the 1st and 2nd, the
// 3rd and 4th, ...; the distance to the section (for wall and shell layers) is the Euclidean
// distance to the nearest polygon edge, computed in a band of (layers + 1) dp about each edge.
//
// Selections mirror the 3D voxelization (voxelize.hpp):
//   solid        every point inside the section;
//   inner_shell  inside points at distance < layers dp from the section's boundary;
//   outer_shell  outside points at distance < layers dp from the boundary, together with the
//                outside points within `layers` lattice steps along x and z of an inside point
//                (a square dilation, so the corners of a rectangle are filled as a box's are),
//                the wall rule of gencase's 3D meshes.
//
// Mass properties per unit depth (MassProperties fields: volume holds the area A in m², mass
// is density A, in kg per metre of depth), of the lamina in the plane y = 0 about its centroid
// (x̄, 0, z̄):
//   I_xx = ρ ∫ z'² dA,   I_zz = ρ ∫ x'² dA,   I_xz = I_zx = −ρ ∫ x' z' dA,
//   I_yy = ρ ∫ (x'² + z'²) dA   (the polar moment: the axis a 2D body rotates about),
// with x' = x − x̄, z' = z − z̄ and the y row and column otherwise zero. From the lattice points
// each particle is a point of mass ρ dp² (the integrals become sums); from the polygons the
// integrals are exact (Green's theorem over each edge (x_i, z_i) → (x_j, z_j), with
// c = x_i z_j − x_j z_i:
//   A = Σ c / 2,  ∫x = Σ (x_i + x_j) c / 6,  ∫z = Σ (z_i + z_j) c / 6,
//   ∫x² = Σ (x_i² + x_i x_j + x_j²) c / 12,  ∫z² = Σ (z_i² + z_i z_j + z_j²) c / 12,
//   ∫xz = Σ (x_i z_j + 2 x_i z_i + 2 x_j z_j + x_j z_i) c / 24,
// each polygon taken counter-clockwise in (x, z) and counted +1 at even nesting depth, −1 at
// odd (a hole), which is the even-odd rule).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/lattice.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh.hpp"
#include "geometry/voxelize.hpp"

namespace scree::geometry {

struct MeshSection {
  /// Closed polygons in (x, z), the last point joined to the first.
  std::vector<std::vector<Eigen::Vector2d>> polygons;
};

/// The section of a closed mesh by the plane y = `y` (CGAL::Polygon_mesh_slicer). Throws
/// std::runtime_error naming `name` when the plane misses the mesh (giving the mesh's y range)
/// or cuts it along an open polyline (the mesh is not closed).
MeshSection slice_mesh_at_y(const Mesh& mesh, double y, const std::string& name = "mesh");

/// Even-odd inside test of the point (x, z).
bool section_contains(const MeshSection& section, const Eigen::Vector2d& point);

/// Euclidean distance from (x, z) to the nearest polygon edge.
double section_distance(const MeshSection& section, const Eigen::Vector2d& point);

struct SectionLatticeResult {
  std::vector<LatticeIndex> indices;        ///< (i, 0, k), selected points
  std::vector<Eigen::Vector3d> positions;   ///< ((i + 1/2) dp, 0, (k + 1/2) dp), same order
  std::size_t interior_count = 0;           ///< points inside the section (all modes)
  std::vector<LatticeIndex> added_indices;  ///< match_moments: outside points the body took
  /// Mass properties per unit depth of every inside point at unit density (point masses dp²),
  /// for solid and inner_shell modes; zero for outer_shell (walls).
  MassProperties solid_properties;
};

/// The 2D lattice points of spacing `dp` selected by `mode` (layers for the shell modes).
/// With `match_moments` (bodies; solid and inner_shell modes) the inside points are first
/// moment-matched to the section's exact area, centroid and inertia (moment_matching.hpp):
/// points within dp/2 of the boundary may be added or removed, and the selection and
/// solid_properties are those of the matched body. Throws std::invalid_argument for dp <= 0 or
/// layers < 1 in a shell mode, and std::runtime_error naming `name` when the selection is empty
/// (a section thinner than dp).
SectionLatticeResult section_lattice_points(const MeshSection& section, double dp,
                                            FillMode mode = FillMode::solid, int layers = 1,
                                            const std::string& name = "mesh",
                                            bool match_moments = false);

/// Mass properties per unit depth of 2D lattice particles at (x, 0, z), each of mass
/// density dp² (see above). Throws std::invalid_argument for an empty set or dp <= 0.
MassProperties section_lattice_mass_properties(const std::vector<Eigen::Vector3d>& positions,
                                               double dp, double density);

/// Exact mass properties per unit depth of the section (even-odd region of its polygons).
/// Throws std::invalid_argument when the area is not positive.
MassProperties section_mass_properties(const MeshSection& section, double density = 1.0);

}  // namespace scree::geometry
