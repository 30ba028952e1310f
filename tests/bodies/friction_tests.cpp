// A block on a 30 degree incline (../shared/reference/dem/friction_and_incline.md): sliding with
// kinetic friction mu, a = g (sin theta - mu cos theta) within 2 %; held by static friction when
// tan theta < mu, no creep beyond 1 dp in 2 s. The incline is a flat wall of particles with the
// gravity turned by theta (the same mechanics, and the wall stays on the lattice).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "dem_scene.hpp"

using namespace scree;
using namespace scree::testing;

namespace {

constexpr double kDp = 0.01;
constexpr double kTheta = 30.0 * 3.14159265358979323846 / 180.0;
constexpr double kGravity = 9.81;

io::CaseData block_on_incline(double kinetic, double static_friction, int side, int layers) {
  DemSceneBuilder scene(kDp, {-0.1, -0.1, -0.05}, {1.1, 0.1, 0.15});
  scene.set_gravity({kGravity * std::sin(kTheta), 0.0, -kGravity * std::cos(kTheta)});
  io::MaterialRecord granite = seed_material("granite", kinetic);
  granite.static_friction = static_friction;
  scene.materials().materials = {granite};
  scene.materials().wall_material = "granite";
  scene.add_wall({{-0.05, -0.05, -kDp}, {1.05, 0.05, 0.0}});
  // A side x side x layers block whose bottom layer is exactly dp above the wall's top
  // (touching), wide enough not to topple (tan theta < width / height).
  const double half = 0.5 * (side - 1) * kDp;
  scene.add_body({{0.0, -half, kDp}, {2 * half, half, layers * kDp}}, "granite", 2650.0);
  return scene.build();
}

// Centre x after the run, and the least-squares acceleration of x(t) over [t_begin, t_end].
struct SlideResult {
  double acceleration = 0.0;
  double travel = 0.0;
};

SlideResult slide(double kinetic, double static_friction, double t_begin, double t_end, int side,
                  int layers) {
  SceneRun run(block_on_incline(kinetic, static_friction, side, layers));
  const double x0 = run.bodies().states[0].centre.x;
  // Fit x = c0 + c1 t + c2 t^2 (normal equations over the samples).
  double s[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
  while (run.time() < t_end) {
    run.step();
    const double t = run.time();
    if (t < t_begin) continue;
    const double x = run.bodies().states[0].centre.x - x0;
    double power = 1.0;
    for (int k = 0; k < 5; ++k) {
      s[k] += power;
      if (k < 3) r[k] += power * x;
      power *= t;
    }
  }
  // Solve the 3x3 system [s0 s1 s2; s1 s2 s3; s2 s3 s4] c = r by Cramer's rule.
  const auto det = [](double a, double b, double c, double d, double e, double f, double g,
                      double h, double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  };
  const double d = det(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  const double d2 = det(s[0], s[1], r[0], s[1], s[2], r[1], s[2], s[3], r[2]);
  SlideResult result;
  result.acceleration = 2.0 * d2 / d;
  result.travel = run.bodies().states[0].centre.x - x0;
  return result;
}

}  // namespace

TEST_CASE("a block slides down a 30 degree incline at g (sin - mu cos)",
          "[bodies][dem][validation]") {
  for (const double mu : {0.2, 0.3}) {
    const double expected = kGravity * (std::sin(kTheta) - mu * std::cos(kTheta));
    const SlideResult result = slide(mu, mu, 0.05, 0.35, 7, 5);
    std::printf("incline 30 deg, mu %.1f: a = %.4f m/s^2 (expected %.4f, %+.2f %%)\n", mu,
                result.acceleration, expected, 100.0 * (result.acceleration / expected - 1.0));
    CHECK(result.acceleration == Approx(expected).epsilon(0.02));
  }
}

TEST_CASE("a block held by static friction does not creep", "[bodies][dem][validation]") {
  // tan 30 = 0.577 < mu_s = 0.7 (kinetic 0.6).
  const SlideResult result = slide(0.6, 0.7, 0.0, 2.0, 5, 3);
  std::printf("incline 30 deg, mu_s 0.7: travel in 2 s = %.3e m (%.4f dp)\n", result.travel,
              result.travel / kDp);
  CHECK(std::fabs(result.travel) < kDp);
  CHECK(std::fabs(result.travel) < 0.01 * kDp);  // far below the 1 dp asked: it sticks
}
