// The portable pieces of a debris field: the SplitMix64 stream against the reference values,
// uniform rotations, the basic-operation log / exp / cube root against the standard library,
// grain-size curves (CSV, Fuller, Rosin-Rammler, D-values, truncation) and the parity
// rasterizer against exact point counts.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/debris_rasterize.hpp"
#include "geometry/grain_size_curve.hpp"
#include "geometry/primitive_meshes.hpp"
#include "geometry/random_stream.hpp"

using namespace scree::geometry;

TEST_CASE("SplitMix64 gives the reference implementation's numbers", "[debris][random]") {
  // Vigna's splitmix64.c seeded with 1234567 (the values quoted with the reference code and
  // Java's SplittableRandom tests).
  RandomStream random(1234567);
  CHECK(random.next_integer() == 6457827717110365317ULL);
  CHECK(random.next_integer() == 3203168211198807973ULL);
  CHECK(random.next_integer() == 9817491932198370423ULL);
  CHECK(random.next_integer() == 4593380528125082431ULL);
  CHECK(random.next_integer() == 16408922859458223821ULL);
}

TEST_CASE("uniform numbers and rotations have the right moments", "[debris][random]") {
  RandomStream random(42);
  const int count = 200000;
  double sum = 0, sum_squares = 0;
  double low = 1, high = 0;
  for (int i = 0; i < count; ++i) {
    const double u = random.uniform();
    sum += u;
    sum_squares += u * u;
    low = std::min(low, u);
    high = std::max(high, u);
  }
  CHECK(low >= 0.0);
  CHECK(high < 1.0);
  CHECK(sum / count == Approx(0.5).margin(0.005));
  CHECK(sum_squares / count == Approx(1.0 / 3).margin(0.005));
  // Haar measure on SO(3): E[R] = 0 and E[R_ij^2] = 1/3; the rotation angle theta has the
  // density (1 - cos theta) / pi on [0, pi], so E[cos theta] = -1/2 and E[trace R] =
  // E[1 + 2 cos theta] = 0.
  Eigen::Matrix3d mean = Eigen::Matrix3d::Zero(), mean_squares = Eigen::Matrix3d::Zero();
  double mean_trace = 0;
  const int rotations = 100000;
  for (int i = 0; i < rotations; ++i) {
    const Eigen::Quaterniond q = random.rotation();
    REQUIRE(q.norm() == Approx(1.0).margin(1e-14));
    const Eigen::Matrix3d r = q.toRotationMatrix();
    mean += r / rotations;
    mean_squares += r.cwiseProduct(r) / rotations;
    mean_trace += r.trace() / rotations;
  }
  CHECK(mean.cwiseAbs().maxCoeff() < 0.01);
  CHECK((mean_squares.array() - 1.0 / 3).abs().maxCoeff() < 0.01);
  CHECK(mean_trace == Approx(0.0).margin(0.01));  // 1 + 2 E[cos theta] = 1 - 1 = 0
}

TEST_CASE("portable log, exp and cube root agree with the standard library", "[debris]") {
  RandomStream random(3);
  for (int i = 0; i < 10000; ++i) {
    const double x = std::ldexp(random.uniform(0.5, 1.0), static_cast<int>(random.index(120)) - 60);
    CHECK(portable_log(x) == Approx(std::log(x)).epsilon(1e-15).margin(1e-15));
    CHECK(portable_cube_root(x) == Approx(std::cbrt(x)).epsilon(1e-15));
    const double y = random.uniform(-50, 50);
    CHECK(portable_exp(y) == Approx(std::exp(y)).epsilon(1e-14));
  }
  CHECK(portable_log(1.0) == 0.0);
  CHECK(portable_cube_root(27.0) == Approx(3.0).epsilon(1e-16));
}

TEST_CASE("grain-size curves", "[debris][curve]") {
  SECTION("a CSV table, interpolated in log d") {
    const GrainSizeCurve curve =
        parse_grain_size_csv("# comment\nsize_mm,percent_finer\n10,0\n100,50\n1000,100\n", "c.csv");
    CHECK(curve.points().size() == 3);
    CHECK(curve.fraction_finer(0.1) == Approx(0.5));
    CHECK(curve.fraction_finer(std::sqrt(0.01 * 0.1)) == Approx(0.25));
    CHECK(curve.size_at(0.75) == Approx(std::sqrt(0.1 * 1.0)));
    const GrainSizeStatistics s = grain_size_statistics(curve);
    CHECK(s.d50 == Approx(0.1));
    CHECK(s.d10 == Approx(0.01 * std::pow(10.0, 0.2)));
    CHECK(s.uniformity == Approx(s.d60 / s.d10));
    CHECK(s.curvature == Approx(s.d30 * s.d30 / (s.d10 * s.d60)));
    // Truncation: renormalized above the cut.
    const GrainSizeCurve upper = curve.truncated_below(0.1);
    CHECK(upper.points().front().size == Approx(0.1));
    CHECK(upper.fraction_finer(std::sqrt(0.1)) == Approx(0.5));
  }
  SECTION("bad tables name the file and line") {
    CHECK_THROWS_WITH(parse_grain_size_csv("size,percent\n1,100\n", "c.csv"),
                      Catch::Contains("c.csv:1:") && Catch::Contains("size_mm,percent_finer"));
    CHECK_THROWS_WITH(parse_grain_size_csv("size_mm,percent_finer\n1,50\n2,40\n3,100\n", "c.csv"),
                      Catch::Contains("decreases"));
    CHECK_THROWS_WITH(parse_grain_size_csv("size_mm,percent_finer\n1,50\n2,90\n", "c.csv"),
                      Catch::Contains("100 %"));
    CHECK_THROWS_WITH(parse_grain_size_csv("size_mm,percent_finer\n1,50\nx,90\n", "c.csv"),
                      Catch::Contains("c.csv:3:"));
    CHECK_THROWS_WITH(parse_grain_size_csv("size_mm,percent_finer\n2,50\n1,100\n", "c.csv"),
                      Catch::Contains("increase"));
  }
  SECTION("Fuller and Rosin-Rammler tabulate their formulas") {
    const GrainSizeCurve fuller = fuller_curve(0.01, 0.16, 0.5, 5);
    REQUIRE(fuller.points().size() == 5);
    for (const GrainSizePoint& point : fuller.points())
      CHECK(point.fraction_finer == Approx(std::sqrt(point.size / 0.16)).epsilon(1e-12));
    CHECK(fuller.points()[2].size == Approx(0.04));  // geometric spacing
    const GrainSizeCurve rosin = rosin_rammler_curve(0.01, 0.2, 0.05, 2.0, 9);
    const double low = 1 - std::exp(-std::pow(0.01 / 0.05, 2.0));
    const double high = 1 - std::exp(-std::pow(0.2 / 0.05, 2.0));
    for (const GrainSizePoint& point : rosin.points()) {
      const double expected =
          (1 - std::exp(-std::pow(point.size / 0.05, 2.0)) - low) / (high - low);
      CHECK(point.fraction_finer == Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE("the parity rasterizer finds exactly the lattice points inside", "[debris][raster]") {
  const Lattice lattice{0.1, Eigen::Vector3d::Zero()};
  SECTION("boxes at offsets: the exact count of each axis range") {
    RandomStream random(11);
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::Vector3d low, high;
      std::int64_t expected = 1;
      for (int axis = 0; axis < 3; ++axis) {
        low[axis] = random.uniform(-1, 1);
        high[axis] = low[axis] + random.uniform(0.05, 1.0);
        // Points (i + 1/2) dp strictly inside (low, high).
        const std::int64_t first = static_cast<std::int64_t>(std::floor(low[axis] / 0.1 - 0.5)) + 1;
        const std::int64_t last = static_cast<std::int64_t>(std::ceil(high[axis] / 0.1 - 0.5)) - 1;
        expected *= std::max<std::int64_t>(0, last - first + 1);
      }
      const auto points = lattice_points_inside_closed_mesh(make_box(low, high), lattice);
      CHECK(static_cast<std::int64_t>(points.size()) == expected);
    }
  }
  SECTION("a rotated cube: every point agrees with the half-space test, in lattice order") {
    RandomStream random(5);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Matrix3d rotation = random.rotation().toRotationMatrix();
      const Eigen::Vector3d centre(random.uniform(-1, 1), random.uniform(-1, 1), 0.3);
      Mesh cube = make_box(Eigen::Vector3d::Constant(-0.37), Eigen::Vector3d::Constant(0.37));
      for (Eigen::Vector3d& vertex : cube.vertices) vertex = rotation * vertex + centre;
      const auto points = lattice_points_inside_closed_mesh(cube, lattice);
      std::size_t expected = 0;
      for (std::int64_t k = -20; k <= 20; ++k)
        for (std::int64_t j = -20; j <= 20; ++j)
          for (std::int64_t i = -20; i <= 20; ++i) {
            const Eigen::Vector3d local =
                rotation.transpose() * (lattice.position({i, j, k}) - centre);
            if (local.cwiseAbs().maxCoeff() < 0.37) ++expected;
          }
      CHECK(points.size() == expected);
      for (std::size_t p = 1; p < points.size(); ++p) {
        const auto& a = points[p - 1];
        const auto& b = points[p];
        CHECK((a[2] < b[2] || (a[2] == b[2] && (a[1] < b[1] || (a[1] == b[1] && a[0] < b[0])))));
      }
    }
  }
  SECTION("a row through shared edges and vertices counts once") {
    // A cube whose faces lie exactly on lattice rows' y and z: the rows along its edges.
    const auto points = lattice_points_inside_closed_mesh(
        make_box(Eigen::Vector3d(0.0, 0.05, 0.05), Eigen::Vector3d(0.4, 0.35, 0.35)), lattice);
    // Rows at y, z in {0.05 (on the face), 0.15, 0.25, 0.35 (on the face)}: strictly inside,
    // or on the boundary, counted by the tie rule for one of the two sides only. The exact
    // count is between the strict interior (2 x 2 rows) and the closed box (4 x 4), x in 4.
    CHECK(points.size() >= 2 * 2 * 4);
    CHECK(points.size() <= 4 * 4 * 4);
    // Every row has an even number of crossings: no point is outside the closed box.
    for (const auto& point : points) {
      const Eigen::Vector3d position = lattice.position(point);
      CHECK(position.x() > 0.0);
      CHECK(position.x() < 0.4);
      CHECK(position.y() >= 0.05 - 1e-12);
      CHECK(position.z() <= 0.35 + 1e-12);
    }
  }
}
