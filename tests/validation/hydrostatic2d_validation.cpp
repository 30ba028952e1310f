// 2D hydrostatic tank (Adami et al. 2012, sec. 6 setup; ../shared/reference/fluid_tests): after
// settling, the interior pressure matches rho0 g (H - z) within 2 % of rho0 g H, no particle is
// lost, and max |u| < 1e-3 sqrt(g H) (issue 2 tolerances).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "solver/io/case_parameters.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"
#include "solver/physics/particle_kind.hpp"
#include "validation_support.hpp"

TEST_CASE("hydrostatic 2D tank settles to rho g (H - z)", "[validation][hydrostatic2d]") {
  const std::string output = scree::validation::run_case(
      std::string(SCREE_SOURCE_DIR) + "/cases/hydrostatic2d/case.xml", "hydrostatic2d", "", "");
  const auto parameters = scree::io::read_case_parameters(
      std::filesystem::path(output).parent_path().string() + "/case/parameters.txt");
  const auto frames = scree::validation::read_frames(output);
  REQUIRE(frames.size() > 10);
  const scree::io::Frame& last = frames.back();
  const double g = 9.81, rho0 = parameters.reference_density, dp = parameters.dp;
  const double tank_width = 0.6;

  const auto kind = last.get_field<std::uint32_t>("kind", 1);
  const auto position = last.get_field<double>("position", 3);
  const auto velocity = last.get_field<float>("velocity", 3);
  const auto density = last.get_field<float>("density", 1);
  const auto pressure = last.get_field<float>("pressure", 1);

  // Free-surface height H: the top fluid particle of each interior column (away from the side
  // walls' meniscus) plus dp/2, averaged over the columns.
  std::size_t fluid_count = 0;
  double fastest = 0.0;
  std::vector<double> column_top(static_cast<std::size_t>(tank_width / dp) + 2, -1.0);
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (!scree::is_fluid(kind[i])) continue;
    ++fluid_count;
    fastest = std::max(fastest, std::sqrt(double(velocity[3 * i]) * velocity[3 * i] +
                                          double(velocity[3 * i + 2]) * velocity[3 * i + 2]));
    const double x = position[3 * i];
    if (x < 0.1 || x > tank_width - 0.1) continue;
    auto& top = column_top[static_cast<std::size_t>(std::max(0.0, x / dp))];
    top = std::max(top, position[3 * i + 2]);
  }
  double top_sum = 0.0;
  int columns = 0;
  for (const double top : column_top) {
    if (top < 0) continue;
    top_sum += top;
    ++columns;
  }
  REQUIRE(columns > 10);
  const double depth = top_sum / columns + 0.5 * dp;
  REQUIRE(fluid_count == parameters.fluid_count);  // no particle lost

  // Shepard-normalised kernel interpolation of the fluid pressure at interior probes.
  const auto kernel = scree::WendlandC2Kernel::make(float(parameters.smoothing_length), 2);
  const double support = 2.0 * parameters.smoothing_length;
  double worst = 0.0;
  std::printf("\n  hydrostatic tank at t = %.2f s, H = %.4f m\n  %8s %8s %10s %10s %7s\n",
              last.time, depth, "x", "z", "p_sph", "rho g(H-z)", "error");
  for (double x = 0.15; x <= 0.45 + 1e-9; x += 0.15) {
    for (double z = support; z <= depth - support; z += 0.05) {
      double weighted = 0.0, weights = 0.0;
      for (std::size_t i = 0; i < kind.size(); ++i) {
        if (!scree::is_fluid(kind[i])) continue;
        const double dx = x - position[3 * i], dz = z - position[3 * i + 2];
        const double r = std::sqrt(dx * dx + dz * dz);
        if (r >= support) continue;
        const double w = kernel.value(float(r)) * parameters.fluid_particle_mass / density[i];
        weighted += w * pressure[i];
        weights += w;
      }
      const double expected = rho0 * g * (depth - z);
      const double error = (weighted / weights - expected) / (rho0 * g * depth);
      worst = std::max(worst, std::abs(error));
      std::printf("  %8.3f %8.3f %10.1f %10.1f %+6.2f%%\n", x, z, weighted / weights, expected,
                  100 * error);
    }
  }
  const double velocity_limit = 1e-3 * std::sqrt(g * depth);
  std::printf(
      "  largest pressure error %.2f %% of rho g H (tolerance 2 %%); max |u| %.2e m/s "
      "(tolerance %.2e)\n",
      100 * worst, fastest, velocity_limit);
  REQUIRE(worst <= 0.02);
  REQUIRE(fastest < velocity_limit);
}
