// Procedural rocks: usable as they come (nothing for check_and_repair to do), principal axes
// ratios as asked, deterministic for a seed and different between seeds, and voxelizable
// through the leak guard.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "geometry/mesh_export.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/procedural_rock.hpp"
#include "geometry/voxelize.hpp"
#include "temporary_directory.hpp"

using namespace scree::geometry;

namespace {

std::vector<RockParameters> parameter_sets() {
  std::vector<RockParameters> sets;
  const struct {
    std::uint64_t seed;
    double size, elongation, flatness, roughness;
  } cases[] = {{1, 1.0, 0.7, 0.7, 0.15},         {2, 0.3, 0.5, 0.6, 0.3},
               {42, 2.0, 0.9, 0.4, 0.5},         {7, 0.05, 1.0, 1.0, 0.2},
               {123456789, 1.0, 0.35, 0.5, 0.1}, {99, 1.0, 0.8, 0.8, 0.0}};
  for (const auto& c : cases) {
    RockParameters parameters;
    parameters.seed = c.seed;
    parameters.size = c.size;
    parameters.elongation = c.elongation;
    parameters.flatness = c.flatness;
    parameters.roughness = c.roughness;
    sets.push_back(parameters);
  }
  return sets;
}

// Semi-axes of the equivalent ellipsoid from the principal moments of inertia, largest first:
// I_a = m (b² + c²) / 5, so a² = 5 (I_b + I_c - I_a) / (2 m).
Eigen::Vector3d equivalent_semi_axes(const Mesh& mesh) {
  const MassProperties properties = mesh_mass_properties(mesh, 1.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(properties.inertia_about_centre);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending: the longest axis first
  const double sum = moments.sum();
  Eigen::Vector3d axes;
  for (int i = 0; i < 3; ++i)
    axes[i] = std::sqrt(5.0 * (sum - 2.0 * moments[i]) / (2.0 * properties.mass));
  return axes;
}

std::string file_bytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("procedural rocks need no repair", "[geometry][rock]") {
  for (const RockParameters& parameters : parameter_sets()) {
    CAPTURE(parameters.seed, parameters.elongation, parameters.flatness, parameters.roughness);
    const Mesh rock = make_procedural_rock(parameters);
    const RepairResult result = check_and_repair_mesh(rock, "rock");
    const RepairReport& report = result.report;
    CHECK(report.usable);
    CHECK(report.closed);
    CHECK(report.manifold);
    CHECK_FALSE(report.self_intersecting);
    CHECK(report.border_edges_before == 0);
    CHECK(report.non_manifold_edges_before == 0);
    CHECK(report.inconsistent_edges_before == 0);
    CHECK(report.signed_volume_before > 0.0);
    CHECK(report.vertices_joined == 0);
    CHECK(report.unused_vertices_removed == 0);
    CHECK(report.degenerate_faces_removed == 0);
    CHECK(report.duplicate_faces_removed == 0);
    CHECK(report.non_manifold_vertices_split == 0);
    CHECK(report.holes_found == 0);
    CHECK(report.self_intersections_removed == 0);
    CHECK(report.faces_flipped == 0);
    CHECK(report.triangles_after == rock.triangle_count());
    CHECK(report.vertices_after == rock.vertex_count());
  }
}

TEST_CASE("procedural rocks have the asked axes ratios and size", "[geometry][rock]") {
  for (const RockParameters& parameters : parameter_sets()) {
    CAPTURE(parameters.seed, parameters.elongation, parameters.flatness, parameters.roughness);
    const Mesh rock = make_procedural_rock(parameters);
    const Eigen::Vector3d axes = equivalent_semi_axes(rock);
    CHECK(axes[1] / axes[0] == Approx(parameters.elongation).epsilon(0.10));
    CHECK(axes[2] / axes[1] == Approx(parameters.flatness).epsilon(0.10));
    CHECK(2.0 * axes[0] == Approx(parameters.size).epsilon(0.10));
    // Principal axes along x (longest), y, z: the bounding box is ordered the same way.
    const Eigen::Vector3d extent = bounding_box(rock).extent();
    if (parameters.elongation < 0.9) CHECK(extent.x() > extent.y());
    if (parameters.flatness < 0.9) CHECK(extent.y() > extent.z());
    // Centred at the origin.
    const MassProperties properties = mesh_mass_properties(rock, 1.0);
    CHECK(properties.centre_of_mass.norm() < 1e-9 * parameters.size);
  }
}

TEST_CASE("a rock is irregular: roughness moves the surface off the ellipsoid",
          "[geometry][rock]") {
  RockParameters parameters;
  parameters.elongation = 1.0;
  parameters.flatness = 1.0;
  parameters.roughness = 0.3;
  const Mesh rock = make_procedural_rock(parameters);
  double nearest = 1e300, farthest = 0.0;
  for (const Eigen::Vector3d& vertex : rock.vertices) {
    nearest = std::min(nearest, vertex.norm());
    farthest = std::max(farthest, vertex.norm());
  }
  CHECK(farthest / nearest > 1.2);
  parameters.roughness = 0.0;
  const Mesh smooth = make_procedural_rock(parameters);
  nearest = 1e300;
  farthest = 0.0;
  for (const Eigen::Vector3d& vertex : smooth.vertices) {
    nearest = std::min(nearest, vertex.norm());
    farthest = std::max(farthest, vertex.norm());
  }
  CHECK(farthest / nearest < 1.01);
}

TEST_CASE("the same seed gives the same bytes, another seed another rock", "[geometry][rock]") {
  scree::geometry::testing::TemporaryDirectory directory;
  RockParameters parameters;
  parameters.seed = 2024;
  write_stl_binary(directory.file("first.stl"), make_procedural_rock(parameters));
  write_stl_binary(directory.file("second.stl"), make_procedural_rock(parameters));
  const std::string first = file_bytes(directory.file("first.stl"));
  REQUIRE(first.size() > 84);
  CHECK(first == file_bytes(directory.file("second.stl")));

  parameters.seed = 2025;
  write_stl_binary(directory.file("other.stl"), make_procedural_rock(parameters));
  CHECK(first != file_bytes(directory.file("other.stl")));

  // Different seeds move the vertices, not just the bytes: same topology, other positions.
  RockParameters one, two;
  one.seed = 1;
  two.seed = 2;
  const Mesh a = make_procedural_rock(one);
  const Mesh b = make_procedural_rock(two);
  REQUIRE(a.vertex_count() == b.vertex_count());
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < a.vertex_count(); ++i)
    largest_difference = std::max(largest_difference, (a.vertices[i] - b.vertices[i]).norm());
  CHECK(largest_difference > 0.05 * one.size);
}

TEST_CASE("procedural rocks voxelize through the leak guard", "[geometry][rock]") {
  for (const RockParameters& parameters : parameter_sets()) {
    CAPTURE(parameters.seed, parameters.elongation, parameters.flatness, parameters.roughness);
    const Mesh rock = make_procedural_rock(parameters);
    Lattice lattice;
    // About 8 particles across the shortest axis.
    lattice.spacing = parameters.size * parameters.elongation * parameters.flatness / 8.0;
    VoxelizeResult voxels;
    REQUIRE_NOTHROW(voxels = voxelize_mesh(rock, lattice, {}, "rock"));
    CHECK(voxels.interior_count > 0);
    CHECK(voxels.level_set_relative_error <= voxels.volume_tolerance);
    CHECK(voxels.mesh_volume == Approx(mesh_volume(rock)));
  }
}

TEST_CASE("rock parameters out of range are refused", "[geometry][rock]") {
  RockParameters parameters;
  parameters.roughness = 0.6;
  CHECK_THROWS_AS(make_procedural_rock(parameters), std::invalid_argument);
  parameters = {};
  parameters.elongation = 0.0;
  CHECK_THROWS_AS(make_procedural_rock(parameters), std::invalid_argument);
  parameters = {};
  parameters.flatness = 1.5;
  CHECK_THROWS_AS(make_procedural_rock(parameters), std::invalid_argument);
  parameters = {};
  parameters.size = -1.0;
  CHECK_THROWS_AS(make_procedural_rock(parameters), std::invalid_argument);
}
