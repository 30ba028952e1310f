// Continuous (mesh) and discrete (particle) mass properties against closed forms.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/lattice_mass_properties.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/placement.hpp"
#include "geometry/primitive_meshes.hpp"

using namespace scree::geometry;

TEST_CASE("mesh mass properties of a box are exact", "[geometry][mass]") {
  const Eigen::Vector3d low(1.0, -2.0, 0.5), high(3.0, 1.0, 1.5);  // 2 x 3 x 1
  const MassProperties p = mesh_mass_properties(make_box(low, high), 2500.0);
  const double mass = 2500.0 * 6.0;
  CHECK(p.volume == Approx(6.0).epsilon(1e-12));
  CHECK(p.mass == Approx(mass).epsilon(1e-12));
  CHECK((p.centre_of_mass - 0.5 * (low + high)).norm() < 1e-12);
  CHECK(p.inertia_about_centre(0, 0) == Approx(mass * (9.0 + 1.0) / 12.0).epsilon(1e-12));
  CHECK(p.inertia_about_centre(1, 1) == Approx(mass * (4.0 + 1.0) / 12.0).epsilon(1e-12));
  CHECK(p.inertia_about_centre(2, 2) == Approx(mass * (4.0 + 9.0) / 12.0).epsilon(1e-12));
  CHECK(std::abs(p.inertia_about_centre(0, 1)) < 1e-9 * mass);
  CHECK(std::abs(p.inertia_about_centre(1, 2)) < 1e-9 * mass);
}

TEST_CASE("mesh inertia rotates as R I R^T and is independent of translation", "[geometry][mass]") {
  const Mesh box = make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3));
  Mesh placed = box;
  Placement placement;
  placement.rotation_degrees = Eigen::Vector3d(30, -20, 75);
  placement.translation = Eigen::Vector3d(1000.0, -500.0, 20.0);  // far from the origin
  apply_placement(placement, placed);
  const MassProperties original = mesh_mass_properties(box);
  const MassProperties moved = mesh_mass_properties(placed);
  const Eigen::Matrix3d rotation = rotation_matrix(placement.rotation_degrees);
  CHECK(moved.volume == Approx(6.0).epsilon(1e-10));
  CHECK((moved.centre_of_mass - apply_placement(placement, original.centre_of_mass)).norm() < 1e-9);
  const Eigen::Matrix3d expected = rotation * original.inertia_about_centre * rotation.transpose();
  CHECK((moved.inertia_about_centre - expected).norm() < 1e-8 * expected.norm());
}

TEST_CASE("mesh mass properties of a fine sphere and cylinder approach the closed forms",
          "[geometry][mass]") {
  const double radius = 0.7;
  const MassProperties sphere = mesh_mass_properties(make_icosphere(radius, 6));
  const double sphere_volume = 4.0 / 3.0 * M_PI * std::pow(radius, 3);
  CHECK(sphere.volume == Approx(sphere_volume).epsilon(2e-4));
  CHECK(sphere.inertia_about_centre(2, 2) ==
        Approx(0.4 * sphere_volume * radius * radius).epsilon(4e-4));

  const double height = 2.0;
  const MassProperties cylinder = mesh_mass_properties(make_cylinder(radius, height, 512));
  const double cylinder_volume = M_PI * radius * radius * height;
  CHECK(cylinder.volume == Approx(cylinder_volume).epsilon(1e-4));
  CHECK(cylinder.inertia_about_centre(2, 2) ==
        Approx(0.5 * cylinder_volume * radius * radius).epsilon(2e-4));
  CHECK(cylinder.inertia_about_centre(0, 0) ==
        Approx(cylinder_volume * (3 * radius * radius + height * height) / 12).epsilon(2e-4));
}

TEST_CASE("an inside-out mesh is refused by the mass properties", "[geometry][mass]") {
  Mesh box = make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
  for (Triangle& t : box.triangles) std::swap(t[1], t[2]);
  CHECK(mesh_volume(box) == Approx(-1.0));
  CHECK_THROWS_AS(mesh_mass_properties(box), std::invalid_argument);
}

TEST_CASE("lattice mass properties are the point-mass sums", "[geometry][mass]") {
  // A 2 x 2 x 2 block of particles of spacing 0.5 at centres (±0.25): each axis moment is
  // 8 m (0.25² + 0.25²).
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) points.emplace_back(10.25 + 0.5 * i, 0.25 + 0.5 * j, 0.5 * k);
  const double density = 1000.0, dp = 0.5;
  const MassProperties p = lattice_mass_properties(points, dp, density);
  const double m = density * dp * dp * dp;
  CHECK(p.mass == Approx(8 * m));
  CHECK(p.volume == Approx(1.0));
  CHECK((p.centre_of_mass - Eigen::Vector3d(10.5, 0.5, 0.25)).norm() < 1e-12);
  CHECK(p.inertia_about_centre(0, 0) == Approx(8 * m * 2 * 0.0625));
  CHECK(p.inertia_about_centre(2, 2) == Approx(8 * m * 2 * 0.0625));
  CHECK(std::abs(p.inertia_about_centre(0, 1)) < 1e-12);
  CHECK_THROWS_AS(lattice_mass_properties({}, dp, density), std::invalid_argument);
  CHECK_THROWS_AS(lattice_mass_properties(points, 0.0, density), std::invalid_argument);
}
