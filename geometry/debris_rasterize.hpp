// The lattice points inside a closed triangle mesh by ray parity, exact and fast enough to run
// for every trial pose of every rock of a debris field (tens of thousands of small meshes),
// where OpenVDB's signed-distance voxelization (voxelize.hpp) costs milliseconds per mesh.
//
// Method (scanline parity, as in GPU rasterization): for each lattice row (j, k), the ray
// y = (j + 1/2) dp, z = (k + 1/2) dp along x crosses the surface where a triangle's projection on
// the y-z plane covers the row; the crossings are sorted along x and a point lies inside when an
// odd number of crossings precede it. Robustness: a row exactly on a projected edge or vertex is
// given to exactly one of the triangles sharing it by a tie-breaking rule on the edge direction
// (the "top-left" rule of D3D/OpenGL rasterization, Pineda 1988, "A parallel algorithm for
// polygon rasterization", SIGGRAPH), with every shared edge's function evaluated from the same
// operands in the same order (lower vertex index first), so neighbouring triangles see exactly
// opposite values: a watertight mesh is crossed an even number of times along every row and no
// point is counted twice or missed, whatever the orientation of the mesh.
//
// The mesh must be closed (every edge shared by two triangles, as repair_mesh or
// make_procedural_rock give); the result is then the set of points strictly inside.
#pragma once

#include <vector>

#include "geometry/lattice.hpp"
#include "geometry/mesh.hpp"

namespace scree::geometry {

/// The lattice points inside `mesh`, in lattice order (z, then y, then x ascending).
std::vector<LatticeIndex> lattice_points_inside_closed_mesh(const Mesh& mesh,
                                                            const Lattice& lattice);

}  // namespace scree::geometry
