// Voxelization onto the global lattice: volume and inertia against closed forms at
// D/dp >= 20 and their convergence, lattice alignment, shells, the void test, the leak guard.
#include <catch2/catch.hpp>
#include <cmath>
#include <ostream>
#include <random>
#include <set>

#include "geometry/lattice_mass_properties.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/placement.hpp"
#include "geometry/primitive_meshes.hpp"
#include "geometry/voxelize.hpp"

using namespace scree::geometry;

namespace {

struct Errors {
  double volume;
  double inertia;  // largest relative error of the principal moments (diagonal here)
  // The same against the mesh's own continuous properties (mesh_mass_properties), which the
  // discretization converges to; the closed form differs from them by the faceting.
  double mesh_volume;
  double mesh_inertia;
};

// `match`: the body discretization (moment-matched, moment_matching.hpp), else the plain
// lattice points inside the surface.
Errors voxel_errors(const Mesh& mesh, double dp, double exact_volume,
                    const Eigen::Vector3d& exact_inertia_diagonal, bool match = true) {
  Lattice lattice;
  lattice.spacing = dp;
  VoxelizeOptions options;
  options.match_moments = match;
  const VoxelizeResult voxels = voxelize_mesh(mesh, lattice, options);
  const MassProperties p = lattice_mass_properties(voxels.positions, dp, 1.0);
  const MassProperties continuous = mesh_mass_properties(mesh);
  double inertia_error = 0.0, mesh_inertia_error = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double moment = p.inertia_about_centre(axis, axis);
    inertia_error = std::max(inertia_error, std::abs(moment / exact_inertia_diagonal[axis] - 1.0));
    mesh_inertia_error = std::max(
        mesh_inertia_error, std::abs(moment / continuous.inertia_about_centre(axis, axis) - 1.0));
  }
  return {std::abs(p.volume / exact_volume - 1.0), inertia_error,
          std::abs(p.volume / continuous.volume - 1.0), mesh_inertia_error};
}

// An off-lattice centre so that no symmetry of the lattice flatters the count.
const Eigen::Vector3d centre(0.0137, -0.0291, 0.0063);

// Statistics over lattice offsets: the global lattice is fixed, so where a body falls on it
// is arbitrary. A round body's particle count then fluctuates with the offset (the lattice-
// point discrepancy of the Gauss circle and sphere problems), so errors are measured over
// several seeded random offsets, as their largest and root-mean-square values.
struct OffsetStatistics {
  double volume_max = 0, volume_rms = 0, inertia_max = 0, inertia_rms = 0;
  double mesh_volume_rms = 0, mesh_inertia_rms = 0;  // against the mesh (Errors)
};

template <typename MakeMesh>
OffsetStatistics offset_statistics(MakeMesh make_mesh, double dp, double exact_volume,
                                   const Eigen::Vector3d& exact_inertia, bool match = true,
                                   int trials = 8) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  OffsetStatistics statistics;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Vector3d offset(fraction(generator), fraction(generator), fraction(generator));
    const Errors errors =
        voxel_errors(make_mesh(dp * offset), dp, exact_volume, exact_inertia, match);
    statistics.volume_max = std::max(statistics.volume_max, errors.volume);
    statistics.inertia_max = std::max(statistics.inertia_max, errors.inertia);
    statistics.volume_rms += errors.volume * errors.volume / trials;
    statistics.inertia_rms += errors.inertia * errors.inertia / trials;
    statistics.mesh_volume_rms += errors.mesh_volume * errors.mesh_volume / trials;
    statistics.mesh_inertia_rms += errors.mesh_inertia * errors.mesh_inertia / trials;
  }
  statistics.volume_rms = std::sqrt(statistics.volume_rms);
  statistics.inertia_rms = std::sqrt(statistics.inertia_rms);
  statistics.mesh_volume_rms = std::sqrt(statistics.mesh_volume_rms);
  statistics.mesh_inertia_rms = std::sqrt(statistics.mesh_inertia_rms);
  return statistics;
}

std::ostream& operator<<(std::ostream& out, const OffsetStatistics& s) {
  return out << "volume max " << s.volume_max << " rms " << s.volume_rms << ", inertia max "
             << s.inertia_max << " rms " << s.inertia_rms << "; against the mesh: volume rms "
             << s.mesh_volume_rms << ", inertia rms " << s.mesh_inertia_rms;
}

}  // namespace

TEST_CASE("a voxelized sphere has the volume and inertia of the sphere", "[geometry][voxelize]") {
  const double radius = 0.5;
  const double volume = 4.0 / 3.0 * M_PI * std::pow(radius, 3);
  const Eigen::Vector3d inertia = Eigen::Vector3d::Constant(0.4 * volume * radius * radius);
  auto sphere = [&](const Eigen::Vector3d& centre) {
    return make_icosphere(radius, 5, centre);  // 20480 triangles, 0.05 % below the sphere
  };
  const OffsetStatistics plain_20 =
      offset_statistics(sphere, 2 * radius / 20, volume, inertia, false);
  const OffsetStatistics at_10 = offset_statistics(sphere, 2 * radius / 10, volume, inertia);
  const OffsetStatistics at_20 = offset_statistics(sphere, 2 * radius / 20, volume, inertia);
  const OffsetStatistics at_40 = offset_statistics(sphere, 2 * radius / 40, volume, inertia);
  INFO("inside points, D/dp 20: " << plain_20 << "\nmatched, D/dp 10: " << at_10
                                  << "\nmatched, D/dp 20: " << at_20
                                  << "\nmatched, D/dp 40: " << at_40);
  // The plain inside points already meet 1 % for the sphere.
  CHECK(plain_20.volume_max < 0.01);
  CHECK(plain_20.inertia_max < 0.01);
  // Every offset within 1 % at D/dp = 20.
  CHECK(at_20.volume_max < 0.01);
  CHECK(at_20.inertia_max < 0.01);
  CHECK(at_40.volume_max < 0.005);
  CHECK(at_40.inertia_max < 0.005);
  // Converging to the mesh: each halving of dp cuts the rms error against the mesh by more
  // than a factor of 2 (against the closed form the faceting's 0.05-0.1 % remains).
  CHECK(at_20.mesh_volume_rms < 0.5 * at_10.mesh_volume_rms);
  CHECK(at_40.mesh_volume_rms < 0.5 * at_20.mesh_volume_rms);
  CHECK(at_20.mesh_inertia_rms < 0.5 * at_10.mesh_inertia_rms);
  CHECK(at_40.mesh_inertia_rms < 0.5 * at_20.mesh_inertia_rms);
}

TEST_CASE("a voxelized cube matches the cube, at any offset and rotation", "[geometry][voxelize]") {
  const double side = 1.0, dp = side / 20;
  const double volume = side * side * side;
  const Eigen::Vector3d inertia = Eigen::Vector3d::Constant(volume * side * side / 6.0);
  SECTION("axis aligned, off the lattice") {
    const Mesh cube = make_box(centre, centre + Eigen::Vector3d::Constant(side));
    const Errors errors = voxel_errors(cube, dp, volume, inertia, false);
    CHECK(errors.volume < 1e-12);  // 20 x 20 x 20 points exactly
    CHECK(errors.inertia < 0.01);  // point masses: 1 − 1/20² of the continuous value
    CHECK(errors.inertia == Approx(1.0 / 400).epsilon(1e-6));
    const Errors matched = voxel_errors(cube, dp, volume, inertia);
    CHECK(matched.volume < 0.01);
    CHECK(matched.inertia < 0.01);
  }
  SECTION("rotated") {
    Mesh cube =
        make_box(Eigen::Vector3d::Constant(-0.5 * side), Eigen::Vector3d::Constant(0.5 * side));
    Placement placement;
    placement.rotation_degrees = Eigen::Vector3d(17, 31, 43);
    placement.translation = centre;
    apply_placement(placement, cube);
    Lattice lattice;
    lattice.spacing = dp;
    for (const bool match : {false, true}) {
      VoxelizeOptions options;
      options.match_moments = match;
      const VoxelizeResult voxels = voxelize_mesh(cube, lattice, options);
      const MassProperties p = lattice_mass_properties(voxels.positions, dp, 1.0);
      CHECK(std::abs(p.volume / volume - 1.0) < 0.01);
      // Rotate the continuous inertia (isotropic for a cube) and compare the whole tensor.
      const Eigen::Matrix3d exact = inertia.asDiagonal();
      CHECK((p.inertia_about_centre - exact).norm() < 0.01 * exact.norm());
    }
  }
}

TEST_CASE("a voxelized cylinder matches the cylinder", "[geometry][voxelize]") {
  // D = H: at least D/dp particles across in every direction.
  const double radius = 0.5, height = 1.0;
  const double volume = M_PI * radius * radius * height;
  const Eigen::Vector3d inertia(volume * (3 * radius * radius + height * height) / 12,
                                volume * (3 * radius * radius + height * height) / 12,
                                0.5 * volume * radius * radius);
  auto cylinder = [&](const Eigen::Vector3d& centre) {
    return make_cylinder(radius, height, 512, centre);  // area 0.003 % below the circle
  };
  const OffsetStatistics plain_20 =
      offset_statistics(cylinder, 2 * radius / 20, volume, inertia, false);
  const OffsetStatistics at_10 = offset_statistics(cylinder, 2 * radius / 10, volume, inertia);
  const OffsetStatistics at_20 = offset_statistics(cylinder, 2 * radius / 20, volume, inertia);
  const OffsetStatistics at_40 = offset_statistics(cylinder, 2 * radius / 40, volume, inertia);
  INFO("inside points, D/dp 20: " << plain_20 << "\nmatched, D/dp 10: " << at_10
                                  << "\nmatched, D/dp 20: " << at_20
                                  << "\nmatched, D/dp 40: " << at_40);
  // The plain inside points of the circular section fluctuate with the offset (Gauss circle
  // problem): I_zz = M R²/2 is off by up to 1.8 % at D/dp = 20. Moment matching removes this.
  CHECK(plain_20.inertia_max > 0.01);
  // Every offset within 1 % at D/dp = 20.
  CHECK(at_20.volume_max < 0.01);
  CHECK(at_20.inertia_max < 0.01);
  CHECK(at_40.volume_max < 0.005);
  CHECK(at_40.inertia_max < 0.005);
  CHECK(at_20.mesh_volume_rms < 0.5 * at_10.mesh_volume_rms);
  CHECK(at_40.mesh_volume_rms < 0.5 * at_20.mesh_volume_rms);
  CHECK(at_20.mesh_inertia_rms < 0.5 * at_10.mesh_inertia_rms);
  CHECK(at_40.mesh_inertia_rms < 0.5 * at_20.mesh_inertia_rms);
}

TEST_CASE("particles sit on the one global lattice", "[geometry][voxelize]") {
  Lattice lattice;
  lattice.spacing = 0.04;
  lattice.origin = Eigen::Vector3d(0.01, -0.02, 0.003);
  const Mesh sphere = make_icosphere(0.3, 4, Eigen::Vector3d(0.11, 0.07, -0.05));
  const VoxelizeResult voxels = voxelize_mesh(sphere, lattice);
  REQUIRE(voxels.indices.size() == voxels.positions.size());
  REQUIRE(voxels.indices.size() == voxels.interior_count);
  std::set<LatticeIndex> unique(voxels.indices.begin(), voxels.indices.end());
  CHECK(unique.size() == voxels.indices.size());
  for (std::size_t n = 0; n < voxels.indices.size(); ++n) {
    const LatticeIndex& i = voxels.indices[n];
    const Eigen::Vector3d expected =
        lattice.origin + lattice.spacing * Eigen::Vector3d(i[0] + 0.5, i[1] + 0.5, i[2] + 0.5);
    REQUIRE((voxels.positions[n] - expected).norm() < 1e-12);
    // Inside the sphere, and every point inside the sphere by a margin is taken.
    REQUIRE((voxels.positions[n] - Eigen::Vector3d(0.11, 0.07, -0.05)).norm() < 0.3 + 1e-9);
  }
  // Every lattice point deeper than a hair inside the sphere is present.
  std::size_t deep_points = 0;
  const LatticeIndex low = lattice.index_containing(Eigen::Vector3d(-0.2, -0.24, -0.36));
  const LatticeIndex high = lattice.index_containing(Eigen::Vector3d(0.42, 0.38, 0.26));
  for (std::int64_t i = low[0]; i <= high[0]; ++i)
    for (std::int64_t j = low[1]; j <= high[1]; ++j)
      for (std::int64_t k = low[2]; k <= high[2]; ++k) {
        const LatticeIndex index{i, j, k};
        // Radius of the icosphere's inscribed polyhedron is > 0.299 at 4 subdivisions.
        if ((lattice.position(index) - Eigen::Vector3d(0.11, 0.07, -0.05)).norm() < 0.295) {
          ++deep_points;
          REQUIRE(unique.count(index) == 1);
        }
      }
  CHECK(deep_points > 1000);
}

TEST_CASE("shells inside and outside the surface", "[geometry][voxelize]") {
  const double side = 1.0, dp = 0.05;  // a cube on cell boundaries: 20 points per side
  const Mesh cube = make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(side));
  Lattice lattice;
  lattice.spacing = dp;
  VoxelizeOptions options;
  options.layers = 3;
  options.mode = FillMode::inner_shell;
  const VoxelizeResult inner = voxelize_mesh(cube, lattice, options);
  CHECK(inner.indices.size() == 20 * 20 * 20 - 14 * 14 * 14);
  for (const LatticeIndex& i : inner.indices) {
    const std::int64_t depth = std::min({i[0], i[1], i[2], 19 - i[0], 19 - i[1], 19 - i[2]});
    REQUIRE(depth >= 0);
    REQUIRE(depth < 3);
  }
  options.mode = FillMode::outer_shell;
  const VoxelizeResult outer = voxelize_mesh(cube, lattice, options);
  // Points within 3 dp of the cube (Euclidean, so rounded edges and corners).
  std::size_t expected = 0;
  for (int i = -3; i < 23; ++i)
    for (int j = -3; j < 23; ++j)
      for (int k = -3; k < 23; ++k) {
        const Eigen::Vector3d p = lattice.position({i, j, k});
        const Eigen::Vector3d outside =
            (p - p.cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(Eigen::Vector3d::Constant(side)));
        const double distance = outside.norm();
        if (distance > 0.0 && distance < 3 * dp - 1e-9) ++expected;
      }
  CHECK(outer.indices.size() == expected);
  // The shells and the solid interleave without overlap.
  const VoxelizeResult solid = voxelize_mesh(cube, lattice);
  std::set<LatticeIndex> solid_set(solid.indices.begin(), solid.indices.end());
  for (const LatticeIndex& i : outer.indices) REQUIRE(solid_set.count(i) == 0);
  for (const LatticeIndex& i : inner.indices) REQUIRE(solid_set.count(i) == 1);
}

TEST_CASE("the void test agrees with the solid fill", "[geometry][voxelize]") {
  Lattice lattice;
  lattice.spacing = 0.05;
  const Mesh sphere = make_icosphere(0.4, 4, centre);
  const VoxelizeResult solid = voxelize_mesh(sphere, lattice);
  std::set<LatticeIndex> solid_set(solid.indices.begin(), solid.indices.end());
  std::vector<LatticeIndex> block;  // a fluid block around the sphere
  for (int i = -12; i < 12; ++i)
    for (int j = -12; j < 12; ++j)
      for (int k = -12; k < 12; ++k) block.push_back({i, j, k});
  const std::vector<bool> inside = lattice_points_inside(sphere, lattice, block);
  std::size_t count = 0;
  for (std::size_t n = 0; n < block.size(); ++n) {
    REQUIRE(inside[n] == (solid_set.count(block[n]) == 1));
    count += inside[n];
  }
  CHECK(count == solid.indices.size());
}

TEST_CASE("the leak guard refuses an open mesh and names it", "[geometry][voxelize]") {
  Mesh sphere = make_icosphere(0.5, 4);
  // Cut away a cap wider than several dp: the exterior floods the interior.
  Mesh open = sphere;
  open.triangles.clear();
  for (const Triangle& t : sphere.triangles) {
    if ((sphere.vertices[t[0]] + sphere.vertices[t[1]] + sphere.vertices[t[2]]).z() < 3 * 0.3) {
      open.triangles.push_back(t);
    }
  }
  Lattice lattice;
  lattice.spacing = 0.05;
  CHECK_NOTHROW(voxelize_mesh(sphere, lattice, {}, "whole sphere"));
  CHECK_THROWS_WITH(voxelize_mesh(open, lattice, {}, "open sphere"),
                    Catch::Contains("open sphere") && Catch::Contains("leaks"));
}

TEST_CASE("a body thinner than dp is refused", "[geometry][voxelize]") {
  const Mesh plate = make_box(Eigen::Vector3d(0.01, 0.01, 0.01), Eigen::Vector3d(1, 1, 0.02));
  Lattice lattice;
  lattice.spacing = 0.1;
  VoxelizeOptions options;
  options.volume_tolerance = 10.0;  // let it through the guard to reach the emptiness check
  CHECK_THROWS_WITH(voxelize_mesh(plate, lattice, options, "plate"), Catch::Contains("plate"));
}

TEST_CASE("the leak guard accepts coarse but closed bodies", "[geometry][voxelize]") {
  // The raw count is off by up to 14 % at 5 particles across; the guard's level-set volume
  // is not, so coarse closed bodies pass and an open one is still refused.
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  Lattice lattice;
  lattice.spacing = 0.2;  // 5 particles across a unit body
  double worst_count_error = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Vector3d offset =
        lattice.spacing *
        Eigen::Vector3d(fraction(generator), fraction(generator), fraction(generator));
    for (const Mesh& body :
         {make_icosphere(0.5, 4, offset), make_cylinder(0.5, 1.0, 128, offset)}) {
      VoxelizeResult voxels;
      REQUIRE_NOTHROW(voxels = voxelize_mesh(body, lattice, {}, "coarse body"));
      CHECK(voxels.level_set_relative_error < 0.03);
      worst_count_error = std::max(worst_count_error, voxels.count_relative_error);
    }
  }
  CHECK(worst_count_error > 0.03);  // the count alone could not have guarded this
  Mesh open = make_icosphere(0.5, 4);
  open.triangles.resize(open.triangles.size() * 3 / 4);
  CHECK_THROWS_WITH(voxelize_mesh(open, lattice, {}, "open coarse sphere"),
                    Catch::Contains("open coarse sphere") && Catch::Contains("leaks"));
}

TEST_CASE("solid and shell bodies report the mass properties of the full solid",
          "[geometry][voxelize]") {
  Lattice lattice;
  lattice.spacing = 0.05;
  lattice.origin = Eigen::Vector3d(100.0, -3.0, 0.01);  // far from zero: sums stay exact
  const Mesh sphere = make_icosphere(0.4, 4, Eigen::Vector3d(100.3, -2.9, 0.2));
  const VoxelizeResult solid = voxelize_mesh(sphere, lattice);
  const MassProperties from_points = lattice_mass_properties(solid.positions, 0.05, 1.0);
  VoxelizeOptions wall;
  wall.mode = FillMode::outer_shell;
  CHECK(voxelize_mesh(sphere, lattice, wall).solid_properties.mass == 0.0);  // walls: none
  for (FillMode mode : {FillMode::solid, FillMode::inner_shell}) {
    VoxelizeOptions options;
    options.mode = mode;
    options.layers = 2;
    const VoxelizeResult voxels = voxelize_mesh(sphere, lattice, options);
    const MassProperties& p = voxels.solid_properties;
    CHECK(p.volume == Approx(from_points.volume).epsilon(1e-12));
    CHECK((p.centre_of_mass - from_points.centre_of_mass).norm() < 1e-10);
    CHECK((p.inertia_about_centre - from_points.inertia_about_centre).norm() <
          1e-9 * from_points.inertia_about_centre.norm());
  }
  const MassProperties granite = with_density(from_points, 2650.0);
  CHECK(granite.mass == Approx(2650.0 * from_points.volume));
  CHECK(granite.inertia_about_centre(0, 0) ==
        Approx(2650.0 * from_points.inertia_about_centre(0, 0)));
}
