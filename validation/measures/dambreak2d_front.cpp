#include "validation/measures/dambreak2d_front.hpp"

#include <algorithm>
#include <cmath>

#include "solver/physics/particle_kind.hpp"
#include "validation/frame_walk.hpp"

namespace scree::validation {

namespace {

constexpr double kGravity = 9.81;

// Fluid particles (x, z) that have at least two other fluid particles within `radius`.
std::vector<std::pair<double, double>> bulk_fluid(const io::Frame& frame, double radius) {
  const auto kind = frame.get_field<std::uint32_t>("kind", 1);
  const auto position = frame.get_field<double>("position", 3);
  std::vector<std::pair<double, double>> fluid;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (is_fluid(kind[i])) fluid.emplace_back(position[3 * i], position[3 * i + 2]);
  std::sort(fluid.begin(), fluid.end());
  std::vector<std::pair<double, double>> bulk;
  const double radius2 = radius * radius;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    int close = 0;
    for (std::size_t j = i; j-- > 0 && fluid[i].first - fluid[j].first < radius && close < 2;) {
      const double dx = fluid[i].first - fluid[j].first, dz = fluid[i].second - fluid[j].second;
      if (dx * dx + dz * dz < radius2) ++close;
    }
    for (std::size_t j = i + 1;
         j < fluid.size() && fluid[j].first - fluid[i].first < radius && close < 2; ++j) {
      const double dx = fluid[i].first - fluid[j].first, dz = fluid[i].second - fluid[j].second;
      if (dx * dx + dz * dz < radius2) ++close;
    }
    if (close >= 2) bulk.push_back(fluid[i]);
  }
  return bulk;
}

}  // namespace

MeasureResult measure_dambreak2d_front(const MeasureRequest& request) {
  const double a = request.number("a");
  const double dp = request.parameters.dp;
  const auto front_reference = read_two_column_csv(request.text("front-reference"));
  const auto height_reference = read_two_column_csv(request.text("height-reference"));

  std::vector<std::pair<double, double>> front, height;  // (T, Z), (tau, H / 2a)
  const double front_scale = std::sqrt(2.0 * kGravity / a), height_scale = std::sqrt(kGravity / a);
  for_each_frame(request.output_directory, [&](const io::Frame& frame) {
    const auto bulk = bulk_fluid(frame, 1.5 * dp);
    double x_front = 0.0, z_top = 0.0;
    for (const auto& [x, z] : bulk) {
      x_front = std::max(x_front, x);
      if (x < 2.0 * dp) z_top = std::max(z_top, z);
    }
    front.emplace_back(frame.time * front_scale, x_front / a);
    height.emplace_back(frame.time * height_scale, (z_top + 0.5 * dp) / (2.0 * a));
  });

  MeasureResult result;
  Series front_series{{"T", "Z_exp", "Z_sph", "error"}, {}};
  double early = 0.0, late = 0.0;
  const double front_end = front.back().first;
  for (const auto& [time, measured] : front_reference) {
    if (time > front_end) continue;
    const double simulated = interpolate(front, time);
    const double error = (simulated - measured) / measured;
    front_series.rows.push_back({time, measured, simulated, error});
    if (time >= 0.5 && time < 2.0) early = std::max(early, std::abs(error));
    if (time >= 2.0 && time <= 3.0) late = std::max(late, std::abs(error));
  }
  Series height_series{{"tau", "H_exp", "H_sph", "error"}, {}};
  double height_worst = 0.0;
  for (const auto& [time, measured] : height_reference) {
    if (time > height.back().first) continue;
    const double simulated = interpolate(height, time);
    const double error = (simulated - measured) / measured;
    height_series.rows.push_back({time, measured, simulated, error});
    height_worst = std::max(height_worst, std::abs(error));
  }
  result.add("front_error_early", early);
  result.add("front_error_late", late);
  result.add("front_error_max", std::max(early, late));
  result.add("height_error_max", height_worst);
  result.add("front_points", double(front_series.rows.size()));
  result.add("height_points", double(height_series.rows.size()));
  result.series.emplace_back("front", front_series);
  result.series.emplace_back("height", height_series);
  return result;
}

}  // namespace scree::validation
