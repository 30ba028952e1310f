// `scree-gencase check FILE`: the printed report and the exit codes.
#include <catch2/catch.hpp>
#include <sstream>

#include "geometry/check_report.hpp"
#include "geometry/mesh_export.hpp"
#include "geometry/primitive_meshes.hpp"
#include "temporary_directory.hpp"

using namespace scree::geometry;
using scree::geometry::testing::TemporaryDirectory;

TEST_CASE("check prints the report of a usable mesh", "[geometry][check]") {
  TemporaryDirectory directory;
  // A 100 mm cube in millimetres, missing nothing.
  write_stl_ascii(directory.file("cube_mm.stl"),
                  make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 100, 100)));
  std::ostringstream out;
  CHECK(run_mesh_check(directory.file("cube_mm.stl"), "mm", out) == 0);
  const std::string text = out.str();
  INFO(text);
  CHECK_THAT(text, Catch::Contains("triangles:            12 read, 12 after repair"));
  CHECK_THAT(text, Catch::Contains("volume (m^3):         0.001"));
  CHECK_THAT(text, Catch::Contains("max 0.1 0.1 0.1"));
  CHECK_THAT(text, Catch::Contains("closed:               yes"));
  CHECK_THAT(text, Catch::Contains("usable:               yes"));
  CHECK_THAT(text, Catch::Contains("8000 particles"));
}

TEST_CASE("check reports filled holes and refusals", "[geometry][check]") {
  TemporaryDirectory directory;
  Mesh sphere = make_icosphere(0.1, 3);
  sphere.triangles.erase(sphere.triangles.begin());  // one missing triangle: a small hole
  write_ply_binary(directory.file("holed.ply"), sphere);
  std::ostringstream filled;
  CHECK(run_mesh_check(directory.file("holed.ply"), "m", filled) == 0);
  CHECK_THAT(filled.str(), Catch::Contains("1 found, 1 filled"));

  Mesh box = make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
  box.triangles.resize(10);  // one side missing: open
  write_obj(directory.file("open.obj"), box);
  std::ostringstream refused;
  CHECK(run_mesh_check(directory.file("open.obj"), "m", refused) == 1);
  CHECK_THAT(refused.str(),
             Catch::Contains("usable:               no") && Catch::Contains("surface is open"));

  std::ostringstream unreadable;
  CHECK(run_mesh_check(directory.file("missing.stl"), "m", unreadable) == 2);
  CHECK_THAT(unreadable.str(), Catch::Contains("missing.stl"));
  std::ostringstream bad_unit;
  CHECK(run_mesh_check(directory.file("open.obj"), "feet", bad_unit) == 2);
  CHECK_THAT(bad_unit.str(), Catch::Contains("use m, cm or mm"));
}
