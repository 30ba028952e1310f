// A <mesh> turned into a set of lattice indices (lattice.hpp) with the geometry library:
// import (assimp, units) -> placement (scale per axis, then R = Rz Ry Rx, then translation)
// -> check and repair (CGAL; refused with the geometry's message when it cannot be repaired)
// -> voxelization onto the case lattice, Lattice{dp, origin 0} (OpenVDB, with the leak guard).
//
//   fluid / void:             the lattice points inside the surface
//   boundary, side="inside":  `layers` layers inside the surface (depth below it < layers dp),
//                             layers="all": every point inside
//   boundary, side="outside": `layers` layers outside: every outside point within layers dp of
//                             the surface (full thickness along the normal of any face) together
//                             with every outside point within `layers` lattice steps along each
//                             axis of an inside point (so corners are filled as a box's are; an
//                             axis-aligned box mesh gives exactly the particles of the box);
//                             built from the narrow band only, never the interior of a tank
//   body:                     every point inside (fill="solid") or the `layers` layers below the
//                             surface (fill="shell"); the mass properties are of the full solid
//
// This header uses no geometry type, so the builder compiles without the geometry library;
// mesh_shapes.cpp is only built with it (SCREE_GENCASE_HAVE_GEOMETRY).
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gencase/case_description.hpp"
#include "gencase/lattice.hpp"
#include "solver/io/body_table.hpp"
#include "solver/io/case_parameters.hpp"

namespace scree::geometry {
struct Mesh;  // geometry/mesh.hpp; only held by pointer here
}

namespace scree::gencase {

// What one mesh went through, for the summary.
struct MeshSummary {
  std::size_t triangles = 0;            // after repair
  std::string repairs;                  // "none", or what check and repair did
  std::string size_warning;             // empty when the size is plausible for dp
  double volume = 0.0;                  // m^3, the repaired, placed mesh
  double level_set_relative_error = 0;  // the leak guard's measure
  std::uint64_t interior_count = 0;     // lattice points inside the surface
};

struct MeshShape {
  std::size_t mesh_index = 0;       // into CaseDescription::meshes
  std::vector<std::uint64_t> keys;  // sorted lattice keys: the points the mesh covers
  MeshSummary summary;
  // Bodies only: the body record (particle_count is set by the builder, which decides which
  // points become particles).
  std::optional<io::BodyRecord> body;
  // Bodies only: the repaired, placed surface that was voxelized (world coordinates at t = 0),
  // for <case>/body_surfaces.vtp (body_surfaces.hpp).
  std::shared_ptr<const geometry::Mesh> surface;
  // Bodies only, sorted lattice keys: every point of the (moment-matched) solid, whose particle
  // mass properties the body record holds, and those of them that lie outside the surface
  // (taken by the moment matching, within dp/2 of the surface; moment_matching.hpp).
  std::vector<std::uint64_t> solid_keys;
  std::vector<std::uint64_t> added_keys;

  bool contains(const LatticeIndex& index) const {
    return std::binary_search(keys.begin(), keys.end(), pack_lattice_key(index));
  }
  bool contains_key(std::uint64_t key) const {
    return std::binary_search(keys.begin(), keys.end(), key);
  }
  // Whether the shape takes the point: its particles, or for a body any point of its solid (a
  // shell body's hollow included).
  bool occupies_key(std::uint64_t key) const {
    if (!solid_keys.empty()) return std::binary_search(solid_keys.begin(), solid_keys.end(), key);
    return contains_key(key);
  }
};

// Throws GencaseError at the mesh's element, with the geometry library's message (which names
// the file) for a missing or unreadable file, a point cloud, a mesh that cannot be repaired, a
// failed leak guard or points beyond the packable lattice range. `body_index` numbers bodies.
MeshShape build_mesh_shape(const MeshDescription& mesh, const io::CaseParameters& parameters,
                           std::uint32_t body_index);

// A body's moment matching may take lattice points up to dp/2 outside its surface. Where such a
// point is also a wall's (a boundary box or boundary mesh of the case) or another body's (a
// point inside that body's surface, or one an earlier body took), the body gives it up: it
// leaves the body's points, and the body's particle mass properties are recomputed from the
// points it keeps. Bodies that touch walls or each other thus never overlap them through the
// matching. `shapes` are all the case's mesh shapes, in case order.
void release_contested_points(std::vector<MeshShape>& shapes, const CaseDescription& description,
                              const io::CaseParameters& parameters);

}  // namespace scree::gencase
