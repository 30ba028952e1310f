// Fuzz target: mesh bytes (STL, OBJ or PLY) through assimp import (import_mesh) and the CGAL
// checks and repairs (check_and_repair_mesh). Bounded: inputs above 64 KiB and meshes above
// 4,000 triangles are skipped. mesh_repair.cpp takes minutes to compile instrumented, so this
// target runs in scripts/fuzz.sh, not in CI (fuzz_mesh_import does).
#include <stdexcept>

#include "fuzz_targets.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_repair.hpp"
#include "mesh_input_file.hpp"

namespace scree::fuzz {

namespace {
constexpr std::size_t kMaximumTriangles = 4000;
}

int fuzz_mesh(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > kMaximumMeshInputBytes) return 0;
  const MeshInputFile file(data, size);
  try {
    const geometry::ImportedMesh imported = geometry::import_mesh(file.path());
    if (imported.mesh.triangles.size() > kMaximumTriangles) return 0;
    const geometry::RepairResult result =
        geometry::check_and_repair_mesh(imported.mesh, "fuzz mesh");
    if (result.report.usable && !(result.report.volume > 0)) __builtin_trap();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace scree::fuzz
