// Mass properties of the solid bounded by a closed, outward-oriented triangle mesh.
//
// Method: divergence theorem, decomposing the solid into signed tetrahedra (reference point,
// triangle) and summing their exact volume, first and second moments. The second-moment
// (covariance) formula of a tetrahedron with one vertex at the origin and the others a, b, c is
//   C = det[a b c] / 120 * (a aᵀ + b bᵀ + c cᵀ + (a+b+c)(a+b+c)ᵀ),
// as in F. Tonon, "Explicit exact formulas for the 3-D tetrahedron inertia tensor in terms of
// its vertex coordinates", J. Math. Stat. 1 (2004) 8-11, and equivalent to D. Eberly,
// "Polyhedral Mass Properties (Revisited)", Geometric Tools (2002). The inertia tensor is
// I = trace(C) 1 − C, moved to the centre of mass with the parallel-axis theorem.
#pragma once

#include "geometry/mass_properties.hpp"
#include "geometry/mesh.hpp"

namespace scree::geometry {

/// Signed volume enclosed by the mesh (positive for a closed, outward-oriented mesh).
double mesh_volume(const Mesh& mesh);

/// Mass properties of the solid at uniform `density` (kg/m³; 1 gives volume moments).
/// The mesh must be closed and outward oriented (see mesh_repair.hpp); throws
/// std::invalid_argument when the enclosed volume is not positive.
MassProperties mesh_mass_properties(const Mesh& mesh, double density = 1.0);

}  // namespace scree::geometry
