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

  bool contains(const LatticeIndex& index) const {
    return std::binary_search(keys.begin(), keys.end(), pack_lattice_key(index));
  }
  bool contains_key(std::uint64_t key) const {
    return std::binary_search(keys.begin(), keys.end(), key);
  }
};

// Throws GencaseError at the mesh's element, with the geometry library's message (which names
// the file) for a missing or unreadable file, a point cloud, a mesh that cannot be repaired, a
// failed leak guard or points beyond the packable lattice range. `body_index` numbers bodies.
MeshShape build_mesh_shape(const MeshDescription& mesh, const io::CaseParameters& parameters,
                           std::uint32_t body_index);

}  // namespace scree::gencase
