// Import through assimp of files written here: every format, line endings, units,
// placement, merging, and the refusals (point cloud, empty file, missing file, bad unit).
#include <catch2/catch.hpp>
#include <fstream>

#include "geometry/mesh_export.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/primitive_meshes.hpp"
#include "geometry/size_plausibility.hpp"
#include "temporary_directory.hpp"

using namespace scree::geometry;
using scree::geometry::testing::TemporaryDirectory;

namespace {

const Mesh& reference_sphere() {
  static const Mesh sphere = make_icosphere(0.5, 2, Eigen::Vector3d(0.25, -0.5, 1.0));  // 320
  return sphere;
}

void check_same_solid(const ImportedMesh& imported, const Mesh& expected, double scale = 1.0) {
  CHECK(imported.mesh.triangles.size() == expected.triangles.size());
  CHECK(imported.mesh.vertices.size() == expected.vertices.size());  // corners joined
  const double volume = mesh_volume(expected) * scale * scale * scale;
  CHECK(mesh_volume(imported.mesh) == Approx(volume).epsilon(1e-5));
  const BoundingBox box = bounding_box(imported.mesh), reference = bounding_box(expected);
  CHECK((box.minimum - scale * reference.minimum).norm() < 1e-6 * scale);
  CHECK((box.maximum - scale * reference.maximum).norm() < 1e-6 * scale);
}

}  // namespace

TEST_CASE("STL, OBJ and PLY files import to the same welded mesh", "[geometry][import]") {
  TemporaryDirectory directory;
  const Mesh& sphere = reference_sphere();
  SECTION("STL ASCII") {
    write_stl_ascii(directory.file("sphere.stl"), sphere);
    check_same_solid(import_mesh(directory.file("sphere.stl")), sphere);
  }
  SECTION("STL binary") {
    write_stl_binary(directory.file("sphere.stl"), sphere);
    check_same_solid(import_mesh(directory.file("sphere.stl")), sphere);
  }
  SECTION("OBJ") {
    write_obj(directory.file("sphere.obj"), sphere);
    check_same_solid(import_mesh(directory.file("sphere.obj")), sphere);
  }
  SECTION("PLY ASCII") {
    write_ply_ascii(directory.file("sphere.ply"), sphere);
    check_same_solid(import_mesh(directory.file("sphere.ply")), sphere);
  }
  SECTION("PLY binary") {
    write_ply_binary(directory.file("sphere.ply"), sphere);
    check_same_solid(import_mesh(directory.file("sphere.ply")), sphere);
  }
}

TEST_CASE("CR-only and CRLF line endings are read", "[geometry][import]") {
  TemporaryDirectory directory;
  const Mesh& sphere = reference_sphere();
  SECTION("PLY ASCII with CR only") {
    write_ply_ascii(directory.file("cr.ply"), sphere, "\r");
    check_same_solid(import_mesh(directory.file("cr.ply")), sphere);
  }
  SECTION("PLY ASCII with CRLF") {
    write_ply_ascii(directory.file("crlf.ply"), sphere, "\r\n");
    check_same_solid(import_mesh(directory.file("crlf.ply")), sphere);
  }
  SECTION("binary PLY with a CR-only header") {
    write_ply_binary(directory.file("cr_binary.ply"), sphere, "\r");
    check_same_solid(import_mesh(directory.file("cr_binary.ply")), sphere);
  }
  SECTION("OBJ with CR only") {
    write_obj(directory.file("cr.obj"), sphere, "\r");
    check_same_solid(import_mesh(directory.file("cr.obj")), sphere);
  }
  SECTION("STL ASCII with CR only") {
    write_stl_ascii(directory.file("cr.stl"), sphere, "\r");
    check_same_solid(import_mesh(directory.file("cr.stl")), sphere);
  }
}

TEST_CASE("units convert to metres and the placement is applied", "[geometry][import]") {
  TemporaryDirectory directory;
  const Mesh box = make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 200, 50));
  write_stl_binary(directory.file("box_mm.stl"), box);
  ImportOptions options;
  options.unit = "mm";
  const ImportedMesh in_millimetres = import_mesh(directory.file("box_mm.stl"), options);
  CHECK(bounding_box(in_millimetres.mesh).extent().isApprox(Eigen::Vector3d(0.1, 0.2, 0.05)));
  options.unit = "cm";
  CHECK(bounding_box(import_mesh(directory.file("box_mm.stl"), options).mesh)
            .extent()
            .isApprox(Eigen::Vector3d(1.0, 2.0, 0.5)));
  options.unit = "inch";
  CHECK_THROWS_WITH(import_mesh(directory.file("box_mm.stl"), options),
                    Catch::Contains("use m, cm or mm"));

  options.unit = "mm";
  options.placement.scale = 2.0;
  options.placement.rotation_degrees = Eigen::Vector3d(0, 0, 90);  // x -> y, y -> -x
  options.placement.translation = Eigen::Vector3d(1, 2, 3);
  const BoundingBox placed = bounding_box(import_mesh(directory.file("box_mm.stl"), options).mesh);
  CHECK((placed.minimum - Eigen::Vector3d(1 - 0.4, 2, 3)).norm() < 1e-6);
  CHECK((placed.maximum - Eigen::Vector3d(1, 2 + 0.2, 3 + 0.1)).norm() < 1e-6);
  options.placement.scale = -1.0;
  CHECK_THROWS_AS(import_mesh(directory.file("box_mm.stl"), options), std::invalid_argument);
}

TEST_CASE("all meshes of a file are merged and joined", "[geometry][import]") {
  TemporaryDirectory directory;
  // Two objects in one OBJ sharing the face x = 1 region's corner positions.
  std::ofstream obj(directory.file("two.obj"));
  const Mesh a = make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
  const Mesh b = make_box(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(3, 1, 1));
  int offset = 1;
  for (const Mesh* part : {&a, &b}) {
    obj << "o part" << offset << '\n';
    for (const Eigen::Vector3d& v : part->vertices) obj << "v " << v.transpose() << '\n';
    for (const Triangle& t : part->triangles) {
      obj << "f " << t[0] + offset << ' ' << t[1] + offset << ' ' << t[2] + offset << '\n';
    }
    offset += static_cast<int>(part->vertices.size());
  }
  obj.close();
  const ImportedMesh imported = import_mesh(directory.file("two.obj"));
  CHECK(imported.source_meshes >= 1);  // assimp may pre-merge meshes of one material
  CHECK(imported.mesh.triangles.size() == 24);
  CHECK(imported.mesh.vertices.size() == 16);
  CHECK(mesh_volume(imported.mesh) == Approx(2.0));
}

TEST_CASE("point clouds, empty and missing files are refused with the file's name",
          "[geometry][import]") {
  TemporaryDirectory directory;
  SECTION("point cloud PLY") {
    std::ofstream ply(directory.file("cloud.ply"));
    ply << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    ply.close();
    CHECK_THROWS_WITH(import_mesh(directory.file("cloud.ply")),
                      Catch::Contains("cloud.ply") && Catch::Contains("no triangles") &&
                          Catch::Contains("point cloud"));
  }
  SECTION("empty file") {
    std::ofstream(directory.file("empty.stl")).close();
    CHECK_THROWS_WITH(import_mesh(directory.file("empty.stl")),
                      Catch::Contains("empty.stl") && Catch::Contains("empty"));
  }
  SECTION("missing file") {
    CHECK_THROWS_WITH(import_mesh(directory.file("nowhere.stl")),
                      Catch::Contains("nowhere.stl") && Catch::Contains("cannot be opened"));
  }
  SECTION("garbage") {
    std::ofstream(directory.file("garbage.ply")) << "this is not a mesh\n";
    CHECK_THROWS_WITH(import_mesh(directory.file("garbage.ply")), Catch::Contains("garbage.ply"));
  }
}

TEST_CASE("implausible sizes for dp are warned about", "[geometry][import]") {
  BoundingBox stone;
  stone.include(Eigen::Vector3d(0, 0, 0));
  stone.include(Eigen::Vector3d(0.3, 0.2, 0.1));  // a 30 cm stone
  CHECK(size_warning(stone, 0.01, "stone.ply", "m").empty());
  // At the limit of 4 particles across but for rounding of a scale: no warning; clearly under it,
  // a warning.
  BoundingBox scaled_cube;
  scaled_cube.include(Eigen::Vector3d(0, 0, 0));
  scaled_cube.include(Eigen::Vector3d(0.079995, 0.079995, 0.079995));
  CHECK(size_warning(scaled_cube, 0.02, "cube.stl", "m").empty());
  CHECK_FALSE(size_warning(scaled_cube, 0.0201, "cube.stl", "m").empty());
  // The same numbers read as millimetres: 0.1 mm thin at dp = 1 cm.
  BoundingBox tiny;
  tiny.include(Eigen::Vector3d(0, 0, 0));
  tiny.include(Eigen::Vector3d(0.0003, 0.0002, 0.0001));
  CHECK_THAT(size_warning(tiny, 0.01, "stone.ply", "mm"),
             Catch::Contains("stone.ply") && Catch::Contains("too small"));
  BoundingBox huge;
  huge.include(Eigen::Vector3d(0, 0, 0));
  huge.include(Eigen::Vector3d(300, 200, 100));  // millimetres read as metres
  CHECK_THAT(size_warning(huge, 0.01, "stone.ply", "m"),
             Catch::Contains("stone.ply") && Catch::Contains("too large"));
}
