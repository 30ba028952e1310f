#include "validation/measures/hydrostatic_tank.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "postproc/kernel_sampler.hpp"
#include "postproc/particle_view.hpp"
#include "solver/physics/particle_kind.hpp"
#include "validation/frame_walk.hpp"

namespace scree::validation {

namespace {

struct TankState {
  double time = 0.0, depth = 0.0, pressure_error = 0.0, velocity = 0.0, gap = 0.0;
  double lost = 0.0;
};

TankState measure_frame(const io::Frame& frame, const io::CaseParameters& parameters, double x_min,
                        double x_max, double floor, const std::vector<double>& probe_x) {
  const double dp = parameters.dp, g = 9.81, rho0 = parameters.reference_density;
  const auto kind = frame.get_field<std::uint32_t>("kind", 1);
  const auto position = frame.get_field<double>("position", 3);
  const auto velocity = frame.get_field<float>("velocity", 3);
  TankState state;
  state.time = frame.time;
  std::map<long, double> column_top, column_bottom;
  double wall_top = -1e30;
  for (std::size_t i = 0; i < kind.size(); ++i) {
    const double x = position[3 * i], z = position[3 * i + 2];
    if (!is_fluid(kind[i])) {
      if (x > x_min && x < x_max && z < floor) wall_top = std::max(wall_top, z);
      continue;
    }
    double speed2 = 0.0;
    for (int axis = 0; axis < 3; ++axis)
      speed2 += double(velocity[3 * i + axis]) * velocity[3 * i + axis];
    state.velocity = std::max(state.velocity, std::sqrt(speed2));
    if (x < x_min || x > x_max) continue;
    const long column = long(std::floor(x / dp));  // particles sit at (i + 0.5) dp: column i
    auto top = column_top.emplace(column, z).first;
    top->second = std::max(top->second, z);
    auto bottom = column_bottom.emplace(column, z).first;
    bottom->second = std::min(bottom->second, z);
  }
  double top_sum = 0.0, bottom_sum = 0.0;
  for (const auto& [column, z] : column_top) top_sum += z;
  for (const auto& [column, z] : column_bottom) bottom_sum += z;
  const double columns = double(std::max<std::size_t>(1, column_top.size()));
  state.depth = top_sum / columns + 0.5 * dp - floor;
  state.gap = (bottom_sum / columns - wall_top) / dp - 1.0;
  state.velocity /= std::sqrt(g * state.depth);
  const auto lost = frame.metadata.find("lost_total");
  if (lost != frame.metadata.end()) state.lost = std::stod(lost->second);

  const postproc::ParticleView view = postproc::make_particle_view(frame, "frame");
  const postproc::KernelSampler sampler(view, parameters);
  const double support = 2.0 * parameters.smoothing_length;
  for (const double x : probe_x) {
    for (double z = floor + support; z <= floor + state.depth - support; z += 0.05) {
      const auto sample = sampler.sample_fluid({x, 0.0, z});
      if (sample.neighbours == 0) continue;
      const double expected = rho0 * g * (state.depth + floor - z);
      state.pressure_error = std::max(
          state.pressure_error, std::abs(sample.pressure - expected) / (rho0 * g * state.depth));
    }
  }
  return state;
}

}  // namespace

MeasureResult measure_hydrostatic_tank(const MeasureRequest& request) {
  const double x_min = request.number("x-min"), x_max = request.number("x-max");
  const double floor = request.number("floor", 0.0), settle = request.number("settle", 0.0);
  std::vector<double> probe_x;
  std::istringstream list(request.text("probe-x"));
  for (std::string item; std::getline(list, item, ',');) probe_x.push_back(std::stod(item));
  if (probe_x.empty()) throw std::invalid_argument("--probe-x names no vertical");
  std::vector<TankState> states;
  for_each_frame(request.output_directory, [&](const io::Frame& frame) {
    if (frame.time + 1e-12 >= settle)
      states.push_back(measure_frame(frame, request.parameters, x_min, x_max, floor, probe_x));
  });
  if (states.empty())
    throw std::runtime_error("no frame after --settle in " + request.output_directory);
  MeasureResult result;
  Series series{{"time", "depth", "pressure_error", "velocity_over_sqrt_gH", "wall_gap_dp",
                 "surface_drift_dp"},
                {}};
  double pressure = 0.0, velocity = 0.0, gap = 0.0, drift = 0.0;
  for (const TankState& state : states) {
    const double surface_drift =
        std::abs(state.depth - states.front().depth) / request.parameters.dp;
    pressure = std::max(pressure, state.pressure_error);
    velocity = std::max(velocity, state.velocity);
    gap = std::max(gap, state.gap);
    drift = std::max(drift, surface_drift);
    series.rows.push_back(
        {state.time, state.depth, state.pressure_error, state.velocity, state.gap, surface_drift});
  }
  result.add("pressure_error_max", pressure);
  result.add("pressure_error_last", states.back().pressure_error);
  result.add("velocity_max", velocity);
  result.add("velocity_last", states.back().velocity);
  result.add("wall_gap_max", gap);
  result.add("wall_gap_last", states.back().gap);
  result.add("surface_drift_max", drift);
  result.add("lost", states.back().lost);
  result.add("settled_frames", double(states.size()));
  result.add("time_last", states.back().time);
  result.series.emplace_back("tank", series);
  return result;
}

}  // namespace scree::validation
