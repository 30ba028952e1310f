// Fuzz target: mesh bytes (STL, OBJ or PLY) through assimp import (import_mesh) only: cheap to
// build, so it runs in CI; fuzz_mesh.cpp adds the CGAL checks.
#include <cmath>
#include <stdexcept>

#include "fuzz_targets.hpp"
#include "geometry/mesh_import.hpp"
#include "mesh_input_file.hpp"

namespace scree::fuzz {

int fuzz_mesh_import(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > kMaximumMeshInputBytes) return 0;
  const MeshInputFile file(data, size);
  try {
    const geometry::ImportedMesh imported = geometry::import_mesh(file.path());
    const std::size_t vertex_count = imported.mesh.vertices.size();
    for (const auto& triangle : imported.mesh.triangles)
      for (const int vertex : triangle)
        if (vertex < 0 || static_cast<std::size_t>(vertex) >= vertex_count) __builtin_trap();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace scree::fuzz
