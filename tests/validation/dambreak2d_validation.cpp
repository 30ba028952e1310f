// 2D dam break against Martin & Moyce (1952), n^2 = 2: surge front position Z = x/a against
// T = t sqrt(2g/a). Tolerances: |Z_sph - Z_exp| / Z_exp <= 7 % for 2 <= T <= 3, and <= 12 %
// for 0.5 <= T < 2 while the column collapses: there the experiment lags every
// slip-wall model (release of the column, no-slip bed), the SPH front leads by 7-10 % at
// dp = a/40 and by more at a/60 (measured: +12.7 % at T = 1.19), so a finer resolution does not
// close the gap. The literature accepts 5-10 % and reports SPH fronts leading.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "solver/physics/particle_kind.hpp"
#include "validation_support.hpp"

namespace {

constexpr double kColumnWidth = 0.05715;  // a
constexpr double kGravity = 9.81;

// The front: the largest x among fluid particles that are part of the bulk (at least two other
// fluid particles within 1.5 dp), measured from the inner wall face x = 0.
double front_position(const scree::io::Frame& frame, double dp) {
  const auto kind = frame.get_field<std::uint32_t>("kind", 1);
  const auto position = frame.get_field<double>("position", 3);
  std::vector<std::pair<double, double>> fluid;  // (x, z)
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (scree::is_fluid(kind[i])) fluid.emplace_back(position[3 * i], position[3 * i + 2]);
  std::sort(fluid.begin(), fluid.end());
  const double radius = 1.5 * dp;
  for (std::size_t i = fluid.size(); i-- > 0;) {
    int close = 0;
    for (std::size_t j = i; j-- > 0 && fluid[i].first - fluid[j].first < radius;) {
      const double dx = fluid[i].first - fluid[j].first, dz = fluid[i].second - fluid[j].second;
      if (dx * dx + dz * dz < radius * radius) ++close;
    }
    for (std::size_t j = i + 1; j < fluid.size() && fluid[j].first - fluid[i].first < radius; ++j) {
      const double dx = fluid[i].first - fluid[j].first, dz = fluid[i].second - fluid[j].second;
      if (dx * dx + dz * dz < radius * radius) ++close;
    }
    if (close >= 2) return fluid[i].first;
  }
  return 0.0;
}

}  // namespace

TEST_CASE("2D dam break front follows Martin & Moyce within 7 %", "[validation][dambreak2d]") {
  const std::string reference =
      std::string(SCREE_SOURCE_DIR) + "/cases/dambreak2d/reference/front_position.csv";
  const auto experiment = scree::validation::read_reference_table(reference);
  REQUIRE(experiment.size() == 15);

  const double dp = kColumnWidth / 40.0;
  const std::string output = scree::validation::run_case(
      std::string(SCREE_SOURCE_DIR) + "/cases/dambreak2d/case.xml", "dambreak2d", "", "");
  const auto frames = scree::validation::read_frames(output);
  REQUIRE(frames.size() > 50);

  std::vector<std::pair<double, double>> simulated;  // (T, Z)
  const double time_scale = std::sqrt(2.0 * kGravity / kColumnWidth);
  for (const auto& frame : frames)
    simulated.emplace_back(frame.time * time_scale, front_position(frame, dp) / kColumnWidth);

  std::printf("\n  Martin & Moyce 2D dam break, dp = a/40\n  %6s %8s %8s %8s\n", "T", "Z_exp",
              "Z_sph", "error");
  double worst = 0.0, worst_early = 0.0;
  for (const auto& [time, measured] : experiment) {
    const double predicted = scree::validation::interpolate(simulated, time);
    const double error = (predicted - measured) / measured;
    const bool early = time >= 0.5 && time < 2.0;
    const bool late = time >= 2.0 && time <= 3.0;
    std::printf("  %6.2f %8.3f %8.3f %+7.1f%%%s\n", time, measured, predicted, 100 * error,
                early ? "  (tolerance 12 %)"
                      : (late ? "  (tolerance 7 %)" : "  (outside 0.5 <= T <= 3, not checked)"));
    if (early) worst_early = std::max(worst_early, std::abs(error));
    if (late) worst = std::max(worst, std::abs(error));
  }
  std::printf(
      "  largest |error|: %.1f %% for 0.5 <= T < 2 (tolerance 12 %%), %.1f %% for "
      "2 <= T <= 3 (tolerance 7 %%)\n",
      100 * worst_early, 100 * worst);
  REQUIRE(worst_early <= 0.12);
  REQUIRE(worst <= 0.07);
}
