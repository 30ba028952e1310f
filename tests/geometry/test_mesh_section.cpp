// Sections of meshes by the plane y = 0 for 2D cases: the slicer's polygons, the 2D lattice
// points and their mass properties per unit depth against closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <ostream>
#include <random>
#include <set>

#include "geometry/mesh_section.hpp"
#include "geometry/placement.hpp"
#include "geometry/primitive_meshes.hpp"

using namespace scree::geometry;

namespace {

// A cylinder of radius r whose axis is the y axis, centred at (x, 0, z): its section by y = 0
// is a disc.
Mesh cylinder_along_y(double radius, double length, int segments, const Eigen::Vector3d& centre) {
  Mesh mesh = make_cylinder(radius, length, segments);
  Placement placement;
  placement.rotation_degrees = Eigen::Vector3d(90, 0, 0);  // z axis onto the y axis
  placement.translation = centre;
  apply_placement(placement, mesh);
  return mesh;
}

struct DiscStatistics {
  double area_max = 0, area_rms = 0, inertia_max = 0, inertia_rms = 0, centre_max = 0;
};

std::ostream& operator<<(std::ostream& out, const DiscStatistics& s) {
  return out << "area max " << s.area_max << " rms " << s.area_rms << ", polar inertia max "
             << s.inertia_max << " rms " << s.inertia_rms << ", centre max " << s.centre_max
             << " R";
}

// Particle area and polar moment of the sliced disc against the circle's closed form, over
// seeded random offsets of the disc on the lattice (as in test_voxelize.cpp).
DiscStatistics disc_statistics(double radius, double dp, bool match_moments, int trials = 16) {
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  const double area = M_PI * radius * radius;
  const double polar = 0.5 * area * radius * radius;  // ∫ r² dA = π R⁴ / 2
  DiscStatistics s;
  for (int trial = 0; trial < trials; ++trial) {
    const double ox = fraction(generator), oz = fraction(generator);
    const Eigen::Vector3d centre(0.0137 + ox * dp, 0.0, -0.0291 + oz * dp);
    const MeshSection section =
        slice_mesh_at_y(cylinder_along_y(radius, 1.0, 512, centre), 0.0, "disc");
    const SectionLatticeResult points =
        section_lattice_points(section, dp, FillMode::solid, 1, "disc", match_moments);
    const MassProperties p = section_lattice_mass_properties(points.positions, dp, 1.0);
    const double area_error = std::abs(p.volume / area - 1.0);
    const double inertia_error = std::abs(p.inertia_about_centre(1, 1) / polar - 1.0);
    s.area_max = std::max(s.area_max, area_error);
    s.inertia_max = std::max(s.inertia_max, inertia_error);
    s.area_rms += area_error * area_error / trials;
    s.inertia_rms += inertia_error * inertia_error / trials;
    s.centre_max = std::max(s.centre_max, (p.centre_of_mass - centre).norm() / radius);
  }
  s.area_rms = std::sqrt(s.area_rms);
  s.inertia_rms = std::sqrt(s.inertia_rms);
  return s;
}

}  // namespace

TEST_CASE("a cylinder along y slices into its disc", "[geometry][section]") {
  const double radius = 0.5;
  const Eigen::Vector3d centre(1.25, 0.0, -0.75);
  const MeshSection section = slice_mesh_at_y(cylinder_along_y(radius, 2.0, 256, centre), 0.0);
  REQUIRE(section.polygons.size() == 1);
  // Each side quad is two triangles: the plane cuts its two vertical edges and its diagonal.
  CHECK(section.polygons[0].size() == 2 * 256);
  for (const Eigen::Vector2d& point : section.polygons[0]) {
    const double r = (point - Eigen::Vector2d(centre.x(), centre.z())).norm();
    REQUIRE(r <= radius * (1 + 1e-12));
    REQUIRE(r >= radius * std::cos(M_PI / 256) * (1 - 1e-12));
  }
  CHECK(section_contains(section, Eigen::Vector2d(centre.x(), centre.z())));
  CHECK_FALSE(section_contains(section, Eigen::Vector2d(centre.x() + 0.51, centre.z())));
  CHECK(section_distance(section, Eigen::Vector2d(centre.x(), centre.z())) ==
        Approx(radius).epsilon(1e-4));
  // The polygon's exact properties: a 256-gon, 0.01 % below the circle.
  const MassProperties exact = section_mass_properties(section, 1000.0);
  const double area = M_PI * radius * radius;
  CHECK(exact.volume == Approx(area).epsilon(2e-4));
  CHECK(exact.mass == Approx(1000.0 * exact.volume));
  CHECK((exact.centre_of_mass - centre).norm() < 1e-12);
  CHECK(exact.inertia_about_centre(1, 1) ==
        Approx(1000.0 * 0.5 * area * radius * radius).epsilon(4e-4));
  CHECK(exact.inertia_about_centre(0, 0) ==
        Approx(1000.0 * 0.25 * area * radius * radius).epsilon(4e-4));
  CHECK(std::abs(exact.inertia_about_centre(0, 2)) < 1e-9);
}

TEST_CASE("a sliced disc's particles have the disc's area and polar inertia",
          "[geometry][section]") {
  const double radius = 0.5;
  // Bodies are moment-matched (moment_matching.hpp); the plain inside points are shown beside.
  const DiscStatistics plain_20 = disc_statistics(radius, 2 * radius / 20, false);
  const DiscStatistics at_10 = disc_statistics(radius, 2 * radius / 10, true);
  const DiscStatistics at_20 = disc_statistics(radius, 2 * radius / 20, true);
  const DiscStatistics at_40 = disc_statistics(radius, 2 * radius / 40, true);
  INFO("inside points, D/dp 20: " << plain_20 << "\nmatched, D/dp 10: " << at_10
                                  << "\nmatched, D/dp 20: " << at_20
                                  << "\nmatched, D/dp 40: " << at_40);
  // Every offset within 1 % at D/dp = 20.
  CHECK(at_20.area_max < 0.01);
  CHECK(at_20.inertia_max < 0.01);
  CHECK(at_20.centre_max < 0.01);
  // Converging as dp shrinks.
  CHECK(at_20.area_rms < at_10.area_rms);
  CHECK(at_40.area_rms < at_20.area_rms);
  CHECK(at_20.inertia_rms < at_10.inertia_rms);
  CHECK(at_40.inertia_rms < at_20.inertia_rms);
}

TEST_CASE("a box slices into a rectangle whose points are the box's", "[geometry][section]") {
  // 1 m x 0.6 m in x-z, aligned to the lattice (dp = 0.05): 20 x 12 points exactly.
  const double dp = 0.05;
  const Mesh box = make_box(Eigen::Vector3d(0.5, -0.3, 0.2), Eigen::Vector3d(1.5, 0.4, 0.8));
  const MeshSection section = slice_mesh_at_y(box, 0.0, "box");
  const SectionLatticeResult solid = section_lattice_points(section, dp);
  CHECK(solid.indices.size() == 20 * 12);
  CHECK(solid.interior_count == 20 * 12);
  for (const LatticeIndex& index : solid.indices) {
    REQUIRE(index[1] == 0);
    REQUIRE(index[0] >= 10);
    REQUIRE(index[0] < 30);
    REQUIRE(index[2] >= 4);
    REQUIRE(index[2] < 16);
  }
  for (const Eigen::Vector3d& position : solid.positions) REQUIRE(position.y() == 0.0);
  // Exact rectangle: area 0.6, polar moment A (a² + b²) / 12.
  const MassProperties exact = section_mass_properties(section);
  CHECK(exact.volume == Approx(0.6));
  CHECK((exact.centre_of_mass - Eigen::Vector3d(1.0, 0.0, 0.5)).norm() < 1e-12);
  CHECK(exact.inertia_about_centre(1, 1) == Approx(0.6 * (1.0 + 0.36) / 12));
  // The particles' properties equal the stored solid properties.
  const MassProperties particles = section_lattice_mass_properties(solid.positions, dp, 1.0);
  CHECK(particles.volume == Approx(0.6));
  CHECK((particles.centre_of_mass - solid.solid_properties.centre_of_mass).norm() < 1e-12);
  CHECK((particles.inertia_about_centre - solid.solid_properties.inertia_about_centre).norm() <
        1e-12);

  SECTION("wall layers inside and outside") {
    const SectionLatticeResult inner =
        section_lattice_points(section, dp, FillMode::inner_shell, 2);
    CHECK(inner.indices.size() == 20 * 12 - 16 * 8);
    const SectionLatticeResult outer =
        section_lattice_points(section, dp, FillMode::outer_shell, 2);
    // A rectangle grown by 2 layers on every side, corners filled: 24 x 16 minus 20 x 12.
    CHECK(outer.indices.size() == 24 * 16 - 20 * 12);
    std::set<LatticeIndex> solid_set(solid.indices.begin(), solid.indices.end());
    for (const LatticeIndex& i : outer.indices) REQUIRE(solid_set.count(i) == 0);
    for (const LatticeIndex& i : inner.indices) REQUIRE(solid_set.count(i) == 1);
  }
}

TEST_CASE("a ring's section is the even-odd region of its two circles", "[geometry][section]") {
  // A tube along y: outer radius 0.5, inner 0.3 (the inner cylinder inside out).
  Mesh tube = cylinder_along_y(0.5, 1.0, 256, Eigen::Vector3d::Zero());
  Mesh hole = cylinder_along_y(0.3, 1.0, 256, Eigen::Vector3d::Zero());
  for (Triangle& t : hole.triangles) std::swap(t[1], t[2]);
  append_mesh(tube, hole);
  const MeshSection section = slice_mesh_at_y(tube, 0.0, "tube");
  REQUIRE(section.polygons.size() == 2);
  CHECK_FALSE(section_contains(section, Eigen::Vector2d(0.0, 0.0)));
  CHECK(section_contains(section, Eigen::Vector2d(0.4, 0.0)));
  const MassProperties exact = section_mass_properties(section);
  CHECK(exact.volume == Approx(M_PI * (0.25 - 0.09)).epsilon(1e-3));
  CHECK(exact.inertia_about_centre(1, 1) ==
        Approx(0.5 * M_PI * (std::pow(0.5, 4) - std::pow(0.3, 4))).epsilon(1e-3));
  const SectionLatticeResult points = section_lattice_points(section, 0.01);
  CHECK(points.solid_properties.volume == Approx(exact.volume).epsilon(0.01));
}

TEST_CASE("a plane that misses the mesh is a clear error", "[geometry][section]") {
  const Mesh sphere = make_icosphere(0.2, 3, Eigen::Vector3d(0.0, 0.5, 0.0));
  CHECK_THROWS_WITH(slice_mesh_at_y(sphere, 0.0, "floating sphere"),
                    Catch::Contains("floating sphere") && Catch::Contains("does not cross") &&
                        Catch::Contains("y range"));
  // A section thinner than dp holds no lattice point.
  const Mesh thin = make_box(Eigen::Vector3d(0.011, -1, 0.011), Eigen::Vector3d(0.012, 1, 0.5));
  CHECK_THROWS_WITH(
      section_lattice_points(slice_mesh_at_y(thin, 0.0, "thin"), 0.1, FillMode::solid, 1, "thin"),
      Catch::Contains("thin") && Catch::Contains("thinner than dp"));
  // An open surface cut across its opening gives an open polyline.
  Mesh open = make_box(Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 1, 1));
  open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 2);  // the z = 0 face
  CHECK_THROWS_WITH(slice_mesh_at_y(open, 0.0, "open box"),
                    Catch::Contains("open box") && Catch::Contains("open polyline"));
}
