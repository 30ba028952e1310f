// Integrated mean curvature M = ∫ H dA against closed forms (the Steiner mean-width term).
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/mesh_curvature.hpp"
#include "geometry/primitive_meshes.hpp"

using namespace scree::geometry;

TEST_CASE("integrated mean curvature of a cube, cylinder and sphere", "[geometry][curvature]") {
  // Cube: 12 edges of length L at exterior angle π/2: M = 1/2 · 12 L π/2 = 3 π L.
  const double side = 2.0;
  CHECK(integrated_mean_curvature(
            make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(side))) ==
        Approx(3 * M_PI * side).epsilon(1e-12));
  // Cylinder: the side has H = 1/(2R) over an area 2 π R H, giving π H; each rim is a circle
  // of length 2 π R at exterior angle π/2, giving π² R / 2. In all: π H + π² R.
  const double radius = 0.5, height = 3.0;
  CHECK(integrated_mean_curvature(make_cylinder(radius, height, 512)) ==
        Approx(M_PI * height + M_PI * M_PI * radius).epsilon(1e-4));
  // Sphere: 4 π R.
  CHECK(integrated_mean_curvature(make_icosphere(radius, 5)) ==
        Approx(4 * M_PI * radius).epsilon(1e-3));
  // Concave edges count negatively: an inside-out cube gives −3 π L.
  Mesh inverted = make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(side));
  for (Triangle& t : inverted.triangles) std::swap(t[1], t[2]);
  CHECK(integrated_mean_curvature(inverted) == Approx(-3 * M_PI * side).epsilon(1e-12));
}
