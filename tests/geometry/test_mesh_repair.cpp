// Each defect gets the right repair or the right refusal.
#include <catch2/catch.hpp>

#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/primitive_meshes.hpp"

using namespace scree::geometry;

namespace {

Mesh unit_cube() {
  return make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
}

}  // namespace

TEST_CASE("a clean closed mesh passes unchanged", "[geometry][repair]") {
  const Mesh sphere = make_icosphere(1.0, 3);
  const RepairResult result = check_and_repair_mesh(sphere, "sphere");
  const RepairReport& r = result.report;
  CHECK(r.usable);
  CHECK(r.closed);
  CHECK(r.manifold);
  CHECK_FALSE(r.self_intersecting);
  CHECK(r.triangles_after == sphere.triangles.size());
  CHECK(r.faces_flipped == 0);
  CHECK(r.holes_found == 0);
  CHECK(r.degenerate_faces_removed == 0);
  CHECK(r.duplicate_faces_removed == 0);
  CHECK(r.volume == Approx(mesh_volume(sphere)).epsilon(1e-12));
}

TEST_CASE("a small hole is filled", "[geometry][repair]") {
  const Mesh sphere = make_icosphere(1.0, 3);
  Mesh holed = sphere;
  // Remove the five faces around vertex 0 (valence 5): a pentagonal hole.
  holed.triangles.erase(
      std::remove_if(holed.triangles.begin(), holed.triangles.end(),
                     [](const Triangle& t) { return t[0] == 0 || t[1] == 0 || t[2] == 0; }),
      holed.triangles.end());
  REQUIRE(holed.triangles.size() == sphere.triangles.size() - 5);
  const RepairResult result = check_and_repair_mesh(holed, "holed sphere");
  const RepairReport& r = result.report;
  CHECK(r.border_edges_before == 5);
  CHECK(r.holes_found == 1);
  CHECK(r.holes_filled == 1);
  CHECK(r.triangles_added >= 3);
  CHECK(r.closed);
  CHECK(r.usable);
  CHECK(r.volume == Approx(mesh_volume(sphere)).epsilon(2e-3));
}

TEST_CASE("flipped faces are turned outward", "[geometry][repair]") {
  SECTION("some faces of a cube") {
    Mesh cube = unit_cube();
    std::swap(cube.triangles[0][1], cube.triangles[0][2]);
    std::swap(cube.triangles[5][1], cube.triangles[5][2]);
    std::swap(cube.triangles[7][1], cube.triangles[7][2]);
    const RepairResult result = check_and_repair_mesh(cube, "cube");
    CHECK(result.report.inconsistent_edges_before > 0);
    CHECK(result.report.faces_flipped == 3);
    CHECK(result.report.usable);
    CHECK(result.report.volume == Approx(1.0));
  }
  SECTION("an inside-out sphere") {
    Mesh sphere = make_icosphere(1.0, 2);
    for (Triangle& t : sphere.triangles) std::swap(t[1], t[2]);
    const RepairResult result = check_and_repair_mesh(sphere, "inverted sphere");
    CHECK(result.report.signed_volume_before < 0.0);
    CHECK(result.report.faces_flipped == sphere.triangles.size());
    CHECK(result.report.usable);
    CHECK(result.report.volume == Approx(-mesh_volume(sphere)));
  }
}

TEST_CASE("duplicated and degenerate faces are removed", "[geometry][repair]") {
  Mesh cube = unit_cube();
  cube.triangles.push_back(cube.triangles[2]);  // same
  cube.triangles.push_back({cube.triangles[4][0], cube.triangles[4][2], cube.triangles[4][1]});
  cube.triangles.push_back({3, 3, 5});  // a repeated vertex
  // A vertex duplicated at the same position, used by one face: joined, not a border.
  cube.vertices.push_back(cube.vertices[7]);
  for (int& corner : cube.triangles[3]) {
    if (corner == 7) corner = 8;
  }
  const RepairResult result = check_and_repair_mesh(cube, "cube");
  CHECK(result.report.duplicate_faces_removed == 2);
  CHECK(result.report.degenerate_faces_removed == 1);
  CHECK(result.report.vertices_joined == 1);
  CHECK(result.report.triangles_after == 12);
  CHECK(result.report.usable);
  CHECK(result.report.volume == Approx(1.0));
}

TEST_CASE("a non-manifold edge between two solids is split, and the touching refused",
          "[geometry][repair]") {
  // Two unit cubes touching along the edge x = y = 1: four faces share that edge. Splitting
  // the edge gives two closed manifold cubes, but they still touch along it, which a volume
  // mesh must not do (the voxelizer and mass properties would be fine, a contact model not).
  Mesh mesh = unit_cube();
  append_mesh(mesh, make_box(Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 2, 1)));
  const RepairResult result = check_and_repair_mesh(mesh, "two cubes");
  CHECK(result.report.non_manifold_edges_before == 1);
  CHECK(result.report.non_manifold_vertices_split >= 2);
  CHECK(result.report.closed);
  CHECK(result.report.manifold);
  CHECK(result.report.self_intersecting);
  CHECK_FALSE(result.report.usable);
  CHECK_THROWS_WITH(repair_mesh(mesh, "two cubes"),
                    Catch::Contains("two cubes") && Catch::Contains("touch"));
  SECTION("apart, the same two cubes are fine") {
    Mesh apart = unit_cube();
    append_mesh(apart, make_box(Eigen::Vector3d(1.5, 1.5, 0), Eigen::Vector3d(2.5, 2.5, 1)));
    CHECK(mesh_volume(repair_mesh(apart, "two cubes apart")) == Approx(2.0));
  }
}

TEST_CASE("a fin on a non-manifold edge leaves the surface open and is refused",
          "[geometry][repair]") {
  Mesh mesh = unit_cube();
  mesh.vertices.emplace_back(0.5, -1.0, -1.0);
  mesh.triangles.push_back({0, 1, 8});  // on the cube's edge 0-1, sticking out
  const RepairResult result = check_and_repair_mesh(mesh, "finned cube");
  CHECK(result.report.non_manifold_edges_before == 1);
  CHECK_FALSE(result.report.usable);
  CHECK_FALSE(result.report.closed);
  CHECK_THROWS_WITH(repair_mesh(mesh, "finned cube"),
                    Catch::Contains("finned cube") && Catch::Contains("open"));
}

TEST_CASE("an open surface is refused, not papered over", "[geometry][repair]") {
  SECTION("a box without its lid") {
    Mesh box = unit_cube();
    box.triangles.erase(box.triangles.begin() + 2, box.triangles.begin() + 4);  // z = 1 face
    const RepairResult result = check_and_repair_mesh(box, "open box");
    CHECK(result.report.border_edges_before == 4);
    CHECK(result.report.holes_found == 1);
    CHECK(result.report.holes_filled == 0);
    CHECK_FALSE(result.report.usable);
    CHECK_THROWS_WITH(repair_mesh(box, "open box"),
                      Catch::Contains("open box") && Catch::Contains("surface is open"));
    SECTION("unless the limit is raised on purpose") {
      RepairOptions options;
      options.maximum_hole_area_fraction = 0.5;
      const Mesh closed = repair_mesh(box, "open box", options);
      CHECK(mesh_volume(closed) == Approx(1.0).epsilon(1e-6));
    }
  }
  SECTION("a hemisphere") {
    Mesh sphere = make_icosphere(1.0, 3);
    Mesh half = sphere;
    half.triangles.clear();
    for (const Triangle& t : sphere.triangles) {
      if ((sphere.vertices[t[0]] + sphere.vertices[t[1]] + sphere.vertices[t[2]]).z() > 0) {
        half.triangles.push_back(t);
      }
    }
    CHECK_THROWS_WITH(repair_mesh(half, "hemisphere"), Catch::Contains("surface is open"));
  }
}

TEST_CASE("self-intersections are refused", "[geometry][repair]") {
  Mesh mesh = unit_cube();
  append_mesh(mesh, make_box(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(1.5, 1.5, 1.5)));
  const RepairResult result = check_and_repair_mesh(mesh, "overlapping cubes");
  CHECK(result.report.closed);
  CHECK(result.report.self_intersecting);
  CHECK(result.report.self_intersecting_pairs > 0);
  CHECK_FALSE(result.report.usable);
  CHECK_THROWS_WITH(repair_mesh(mesh, "overlapping cubes"),
                    Catch::Contains("overlapping cubes") && Catch::Contains("intersect"));
}

TEST_CASE("a local fold of a few triangles is remeshed away", "[geometry][repair]") {
  // Drag one vertex of a sphere past its neighbour: its fan folds over the neighbour's
  // triangles, the kind of local self-intersection scans have.
  const Mesh sphere = make_icosphere(1.0, 3);
  Mesh folded = sphere;
  int neighbour = -1;
  for (const Triangle& t : sphere.triangles) {
    if (t[0] == 20) neighbour = t[1];
  }
  REQUIRE(neighbour >= 0);
  const Eigen::Vector3d moved =
      sphere.vertices[20] + 1.6 * (sphere.vertices[neighbour] - sphere.vertices[20]);
  folded.vertices[20] = moved.normalized();
  const RepairResult result = check_and_repair_mesh(folded, "folded sphere");
  INFO(result.report.lines.back());
  CHECK(result.report.self_intersections_removed > 0);
  CHECK_FALSE(result.report.self_intersecting);
  CHECK(result.report.usable);
  CHECK(result.report.volume == Approx(mesh_volume(sphere)).epsilon(0.01));
  SECTION("refused when repair is switched off") {
    RepairOptions options;
    options.repair_self_intersections = false;
    CHECK_THROWS_WITH(repair_mesh(folded, "folded sphere", options),
                      Catch::Contains("folded sphere") && Catch::Contains("intersect"));
  }
}
