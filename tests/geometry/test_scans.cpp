// Real scans from ${SCREE_SHARED_DIR}/data/scans (see its SOURCES.md), when present: every scan
// loads, is closed after repair, voxelizes, and its voxel volume matches its mesh volume
// within 2 % at 20 particles across its smallest extent. Units: a name with "_mm" is in mm,
// the others are read as metres (the grains' units are not stated; their size is not checked).
#include <catch2/catch.hpp>
#include <filesystem>

#include "geometry/lattice_mass_properties.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/voxelize.hpp"

using namespace scree::geometry;
namespace fs = std::filesystem;

namespace {

const fs::path scan_directory = fs::path(SCREE_SHARED_DIR) / "data" / "scans";

std::vector<fs::path> scan_files() {
  std::vector<fs::path> files;
  if (!fs::is_directory(scan_directory)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(scan_directory)) {
    const std::string extension = entry.path().extension().string();
    if (extension == ".stl" || extension == ".ply" || extension == ".obj") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every real scan loads, closes, voxelizes and keeps its volume", "[geometry][scans]") {
  const std::vector<fs::path> files = scan_files();
  if (files.empty()) {
    WARN("skipped: no scans in " << scan_directory.string() << " (the shared data is absent)");
    return;
  }
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    const bool millimetres = name.find("_mm") != std::string::npos;
    ImportOptions options;
    options.unit = millimetres ? "mm" : "m";
    INFO("scan " << name << " in " << options.unit);
    const ImportedMesh imported = import_mesh(file.string(), options);
    REQUIRE(imported.mesh.triangles.size() > 100);

    RepairReport report;
    Mesh repaired;
    REQUIRE_NOTHROW(repaired = repair_mesh(imported.mesh, name, {}, &report));
    CHECK(report.closed);
    CHECK(report.manifold);
    CHECK_FALSE(report.self_intersecting);
    CHECK(report.volume > 0.0);
    const Eigen::Vector3d extent = report.bounding_box.extent();
    // Where SOURCES.md states the size, check it (the grains' units are not stated).
    if (name == "boulder_SP2A.stl") CHECK(report.volume == Approx(0.41).epsilon(0.03));
    if (name == "boulder_SP3A.stl") CHECK(report.volume == Approx(0.20).epsilon(0.03));
    if (name.rfind("stone_E", 0) == 0) {  // hand-to-boulder stones in m and mm
      CHECK(extent.maxCoeff() > 0.02);
      CHECK(extent.maxCoeff() < 5.0);
    }

    Lattice lattice;
    lattice.spacing = extent.minCoeff() / 20.0;
    VoxelizeResult voxels;
    REQUIRE_NOTHROW(voxels = voxelize_mesh(repaired, lattice, {}, name));
    INFO("triangles " << report.triangles_after << ", holes filled " << report.holes_filled
                      << ", particles " << voxels.interior_count << ", count error "
                      << voxels.count_relative_error << ", level-set error "
                      << voxels.level_set_relative_error);
    CHECK(voxels.count_relative_error < 0.02);
    CHECK(voxels.level_set_relative_error < 0.02);

    const MassProperties continuous = mesh_mass_properties(repaired);
    const MassProperties discrete = lattice_mass_properties(voxels.positions, lattice.spacing, 1.0);
    CHECK((discrete.centre_of_mass - continuous.centre_of_mass).norm() < 0.5 * lattice.spacing);
    CHECK((discrete.inertia_about_centre - continuous.inertia_about_centre).norm() <
          0.05 * continuous.inertia_about_centre.norm());
  }
}

TEST_CASE("the millimetre scan is read in millimetres", "[geometry][scans]") {
  const fs::path file = scan_directory / "stone_E34_mm.ply";
  if (!fs::exists(file)) {
    WARN("skipped: " << file.string() << " is absent");
    return;
  }
  ImportOptions millimetres;
  millimetres.unit = "mm";
  const BoundingBox in_mm = bounding_box(import_mesh(file.string(), millimetres).mesh);
  const BoundingBox as_m = bounding_box(import_mesh(file.string()).mesh);
  CHECK(in_mm.extent().isApprox(0.001 * as_m.extent(), 1e-9));
  // A hand-sized stone: decimetres, not hundreds of metres.
  CHECK(in_mm.extent().maxCoeff() > 0.02);
  CHECK(in_mm.extent().maxCoeff() < 1.0);
}
