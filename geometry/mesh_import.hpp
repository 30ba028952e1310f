// Mesh import with assimp: STL (ASCII and binary), OBJ, PLY (ASCII and binary) and whatever
// else assimp reads. All meshes of a file are merged into one, coincident vertices are joined,
// coordinates are converted to metres and the placement (scale, rotation, translation) applied.
// Line endings: assimp 5.2 reads CR-only (old Mac) and CRLF files itself, which the tests check
// for every text format, so files are not rewritten.
#pragma once

#include <cstddef>
#include <string>

#include "geometry/mesh.hpp"
#include "geometry/placement.hpp"

namespace scree::geometry {

/// Metres per unit for "m", "cm" and "mm" (scan files carry no unit; the case must say it).
/// Throws std::invalid_argument naming the accepted units for anything else.
double metres_per_unit(const std::string& unit);

struct ImportOptions {
  std::string unit = "m";  ///< length unit of the file's coordinates: m, cm or mm
  Placement placement;     ///< applied after the unit conversion, in metres
};

struct ImportedMesh {
  Mesh mesh;                             ///< merged, welded, in metres, placed
  std::size_t source_meshes = 0;         ///< meshes found in the file (merged into one)
  std::size_t source_vertices = 0;       ///< vertices before joining across meshes
  std::size_t skipped_primitives = 0;    ///< points and lines dropped (not triangles)
  bool line_endings_normalised = false;  ///< CR or CRLF line ends rewritten to LF first
};

/// Reads a mesh file. Throws std::runtime_error naming the file and the fix when the file is
/// missing, empty, unreadable, or has no triangles (a point cloud).
ImportedMesh import_mesh(const std::string& path, const ImportOptions& options = {});

}  // namespace scree::geometry
