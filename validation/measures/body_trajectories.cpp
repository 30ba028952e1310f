#include "validation/measures/body_trajectories.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "postproc/body_poses.hpp"

namespace scree::validation {

namespace {

double distance(const postproc::Vector3& a, const postproc::Vector3& b) {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) sum += (a[axis] - b[axis]) * (a[axis] - b[axis]);
  return std::sqrt(sum);
}

// Reference trajectory rows (time, x, z).
std::vector<std::array<double, 3>> read_trajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference trajectory " + path);
  std::vector<std::array<double, 3>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::array<double, 3> row{};
    if (fields >> row[0] >> row[1] >> row[2]) rows.push_back(row);
  }
  if (rows.empty()) throw std::runtime_error("reference trajectory " + path + " has no row");
  return rows;
}

}  // namespace

MeasureResult measure_body_trajectories(const MeasureRequest& request) {
  const auto table = postproc::read_body_poses(postproc::body_poses_path(request.output_directory));
  if (table.times.empty() || table.body_count == 0)
    throw std::runtime_error(postproc::body_poses_path(request.output_directory) +
                             " holds no pose: the run wrote no output");
  const int samples = int(request.number("samples", 31));
  MeasureResult result;
  Series series{{"time", "body", "x", "y", "z"}, {}};
  const double end = table.times.back();
  // bodies = "centroid": the mean centre of all bodies as one trajectory (body 0), the bulk
  // motion of a debris field, whose single rocks follow chaotic paths.
  if (request.text("bodies", "each") == "centroid") {
    const auto centroid_at = [&](double time, postproc::Vector3& centre) {
      centre = {0, 0, 0};
      for (std::uint32_t body = 0; body < table.body_count; ++body) {
        const auto pose = postproc::pose_at_time(table, body, time);
        if (!pose) return false;
        for (int axis = 0; axis < 3; ++axis) centre[axis] += pose->centre[axis] / table.body_count;
      }
      return true;
    };
    postproc::Vector3 first{}, last{};
    centroid_at(table.times.front(), first);
    centroid_at(end, last);
    result.add("displacement_0", distance(last, first));
    result.add("bodies", double(table.body_count));
    for (int k = 0; k < samples; ++k) {
      const double time = end * k / std::max(1, samples - 1);
      postproc::Vector3 centre{};
      if (centroid_at(time, centre))
        series.rows.push_back({time, 0.0, centre[0], centre[1], centre[2]});
    }
    result.add("time_last", end);
    result.series.emplace_back("trajectories", series);
    return result;
  }
  for (std::uint32_t body = 0; body < table.body_count; ++body) {
    double speed = 0.0;
    for (std::size_t t = 0; t < table.times.size(); ++t)
      speed = std::max(speed, distance(table.pose(t, body).velocity, {0, 0, 0}));
    result.add(
        "displacement_" + std::to_string(body),
        distance(table.pose(table.times.size() - 1, body).centre, table.pose(0, body).centre));
    result.add("speed_max_" + std::to_string(body), speed);
    for (int k = 0; k < samples; ++k) {
      const double time = end * k / std::max(1, samples - 1);
      const auto pose = postproc::pose_at_time(table, body, time);
      if (pose)
        series.rows.push_back(
            {time, double(body), pose->centre[0], pose->centre[1], pose->centre[2]});
    }
  }
  const std::string reference = request.text("reference", "");
  if (!reference.empty()) {
    const auto rows = read_trajectory(reference);
    double worst = 0.0, span = 0.0;
    for (const auto& row : rows) {
      if (row[0] > end) break;
      const auto pose = postproc::pose_at_time(table, 0, row[0]);
      if (!pose) continue;
      worst = std::max(worst, std::hypot(pose->centre[0] - row[1], pose->centre[2] - row[2]));
      span = std::max(span, std::hypot(row[1] - rows.front()[1], row[2] - rows.front()[2]));
    }
    result.add("trajectory_error", span > 0 ? worst / span : worst);
  }
  result.add("time_last", end);
  result.series.emplace_back("trajectories", series);
  return result;
}

}  // namespace scree::validation
