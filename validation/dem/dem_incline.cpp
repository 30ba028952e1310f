// dem_incline: a granite block on a 30 degree incline (../shared/reference/dem/
// friction_and_incline.md). Sliding with kinetic friction mu = 0.2 and 0.3:
// a = g (sin theta - mu cos theta) (3.206 and 2.356 m/s^2), fitted by least squares to x(t) over
// [0.05, 0.35] s; held by static friction (mu_s 0.7 > tan 30 = 0.577, kinetic 0.6): the travel in
// 1 s. The incline is a flat wall of particles with the gravity turned by theta (the same
// mechanics, and the wall stays on the lattice). Resolutions: the block's contact patch of 5 x 5,
// 7 x 7 and 10 x 10 particles (dp = 1 cm), two layers thick (the sliding law does not depend on
// the height, and the DEM sub-steps of the stiff granite contact at rest cost per body particle).
#include <cmath>
#include <cstdio>

#include "dem_scene.hpp"
#include "dem_validation.hpp"

namespace scree::dem_validation {

namespace {

using testing::DemSceneBuilder;
using testing::SceneRun;

constexpr double kDp = 0.01;
constexpr double kTheta = 30.0 * 3.14159265358979323846 / 180.0;
constexpr double kGravity = 9.81;

struct Block {
  int side;
  int layers;
};
const Block kBlocks[] = {{5, 2}, {7, 2}, {10, 2}};

// The wall reaches `length` down the incline from the block's back (0.30 m holds the 0.2 m the
// block slides in 0.35 s at mu = 0.2).
io::CaseData block_on_incline(double kinetic, double static_friction, const Block& block,
                              double length) {
  DemSceneBuilder scene(kDp, {-0.1, -0.1, -0.05}, {length + 0.1, 0.1, 0.15});
  scene.set_gravity({kGravity * std::sin(kTheta), 0.0, -kGravity * std::cos(kTheta)});
  io::MaterialRecord granite = testing::seed_material("granite", kinetic);
  granite.static_friction = static_friction;
  scene.materials().materials = {granite};
  scene.materials().wall_material = "granite";
  // The block's bottom layer exactly dp above the wall's top (touching); the wall 3 dp wider
  // than the block on each side.
  const double half = 0.5 * (block.side - 1) * kDp;
  scene.add_wall({{-0.03, -half - 3 * kDp, -kDp}, {length, half + 3 * kDp, 0.0}});
  scene.add_body({{0.0, -half, kDp}, {2 * half, half, block.layers * kDp}}, "granite", 2650.0);
  return scene.build();
}

struct Slide {
  double acceleration = 0.0;  // least-squares fit of x = c0 + c1 t + c2 t^2: a = 2 c2
  double travel = 0.0;        // of the centre along the incline
  unsigned long long steps = 0;
  std::size_t particles = 0;
};

Slide slide(double kinetic, double static_friction, double t_begin, double t_end,
            const Block& block, double length, int threads) {
  const io::CaseData data = block_on_incline(kinetic, static_friction, block, length);
  SceneRun run(data, threads);
  const double x0 = run.bodies().states[0].centre.x;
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
  // The normal equations [s0 s1 s2; s1 s2 s3; s2 s3 s4] c = r by Cramer's rule.
  const auto det = [](double a, double b, double c, double d, double e, double f, double g,
                      double h, double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  };
  const double d = det(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  const double d2 = det(s[0], s[1], r[0], s[1], s[2], r[1], s[2], s[3], r[2]);
  Slide result;
  result.acceleration = 2.0 * d2 / d;
  result.travel = run.bodies().states[0].centre.x - x0;
  result.steps = run.steps();
  result.particles = data.parameters.fluid_count + data.parameters.boundary_count;
  return result;
}

}  // namespace

std::vector<ResultRecord> run_incline(const Options& options) {
  std::vector<ResultRecord> records;
  for (int index = 0; index < 3; ++index) {
    if (!options.runs_resolution(index)) continue;
    const Block& block = kBlocks[index];
    ResultRecord record;
    record.case_name = "dem_incline";
    record.reference =
        "a = g (sin theta - mu cos theta), and no creep while tan theta < mu_s "
        "(../shared/reference/dem/friction_and_incline.md)";
    record.title =
        "Block on a 30 degree incline: sliding at g (sin - mu cos), sticking without creep";
    record.resolution = "block" + std::to_string(block.side) + "x" + std::to_string(block.side) +
                        "x" + std::to_string(block.layers);
    record.resolution_index = index;
    record.dp = kDp;
    const double start = wall_clock();
    double worst = 0.0;
    for (const double mu : {0.2, 0.3}) {
      const double expected = kGravity * (std::sin(kTheta) - mu * std::cos(kTheta));
      const Slide result = slide(mu, mu, 0.05, 0.35, block, 0.30, options.threads);
      record.steps += result.steps;
      record.particles = result.particles;  // the sliding scene's
      const double error = std::fabs(result.acceleration / expected - 1.0);
      worst = std::max(worst, std::isfinite(error) ? error : INFINITY);
      char name[32];
      std::snprintf(name, sizeof name, "acceleration_error_mu%.1f", mu);
      char description[160];
      std::snprintf(description, sizeof description,
                    "|a / a_expected - 1|, a = %.4f m/s^2, expected g (sin - mu cos) = %.4f m/s^2",
                    result.acceleration, expected);
      record.add(name, error, 0.01, "", description);
      std::printf("  dem_incline %s mu %.1f: a %.4f m/s^2 (expected %.4f, %+.3f %%, %llu steps)\n",
                  record.resolution.c_str(), mu, result.acceleration, expected,
                  100.0 * (result.acceleration / expected - 1.0), result.steps);
    }
    record.add("acceleration_error_max", worst, 0.01, "", "the larger of the two sliding errors");
    // Static friction mu_s 0.7, kinetic 0.6: tan 30 deg < mu_s, the block must stay put.
    const Slide held = slide(0.6, 0.7, 0.0, 1.0, block, (block.side + 3) * kDp, options.threads);
    record.steps += held.steps;
    record.add("creep_dp", std::fabs(held.travel) / kDp, 0.01, "dp",
               "travel in 1 s held by static friction (mu_s 0.7 > tan 30 deg), in dp");
    std::printf("  dem_incline %s held (mu_s 0.7): travel in 1 s %.3e dp (%llu steps)\n",
                record.resolution.c_str(), std::fabs(held.travel) / kDp, held.steps);
    record.headline = "acceleration_error_max";
    record.wall_seconds = wall_clock() - start;
    record.finish();
    records.push_back(record);
  }
  return records;
}

}  // namespace scree::dem_validation
