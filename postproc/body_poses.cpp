#include "postproc/body_poses.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "postproc/command_line.hpp"
#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

namespace {

constexpr const char* kHeader = "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz";
constexpr std::size_t kColumns = 15;

bool same_time(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

}  // namespace

std::string body_poses_path(const std::string& output_directory) {
  return (std::filesystem::path(output_directory) / "body_poses.csv").string();
}

BodyPoseTable read_body_poses(const std::string& path) {
  const std::string text = io::read_whole_file(path);
  BodyPoseTable table;
  table.source = path;
  // A running solver appends rows: a last line without its newline is still being written and
  // is left out (so is a last time that does not list every body yet, below).
  const std::size_t complete_end = text.rfind('\n');
  std::istringstream lines(complete_end == std::string::npos ? std::string()
                                                             : text.substr(0, complete_end + 1));
  if (complete_end == std::string::npos && !text.empty()) {
    throw std::runtime_error(path + ": no complete line (expected the header '" +
                             std::string(kHeader) + "')");
  }
  std::string line;
  std::size_t line_number = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + what);
  };
  bool have_header = false;
  std::uint32_t next_body = 0;  // the body index the next row must have
  bool first_time_closed = false;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (!have_header) {
      if (line != kHeader) {
        fail("the header is '" + line + "', expected '" + kHeader +
             "' (body_poses.csv of docs/formats.md)");
      }
      have_header = true;
      continue;
    }
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != kColumns) {
      fail(std::to_string(fields.size()) + " columns, expected " + std::to_string(kColumns) + " (" +
           kHeader + ")");
    }
    double values[kColumns];
    for (std::size_t c = 0; c < kColumns; ++c) {
      try {
        values[c] = parse_number(fields[c], "column " + std::to_string(c + 1));
      } catch (const std::invalid_argument& error) {
        fail(error.what());
      }
      if (!std::isfinite(values[c])) fail("column " + std::to_string(c + 1) + " is not finite");
    }
    const double time = values[0];
    if (values[1] < 0 || values[1] != std::floor(values[1]) || values[1] > 16777215.0) {
      fail("body '" + fields[1] + "' is not a body index (0 .. 2^24 - 1)");
    }
    const auto body = static_cast<std::uint32_t>(values[1]);
    if (body == 0) {
      // A new output time starts: the previous one must have listed every body.
      if (!table.times.empty()) {
        if (!first_time_closed) {
          table.body_count = next_body;
          first_time_closed = true;
        } else if (next_body != table.body_count) {
          fail("the time before " + fields[0] + " lists " + std::to_string(next_body) +
               " bodies, the first time lists " + std::to_string(table.body_count));
        }
        if (!(time > table.times.back() && !same_time(time, table.times.back()))) {
          fail("time " + fields[0] + " does not increase (rows are ordered by time, then body)");
        }
      }
      table.times.push_back(time);
    } else {
      if (table.times.empty() || body != next_body || !same_time(time, table.times.back())) {
        fail("expected body " + std::to_string(table.times.empty() ? 0 : next_body) + " at time " +
             (table.times.empty() ? fields[0] : std::to_string(table.times.back())) +
             ", found body " + fields[1] + " at time " + fields[0] +
             " (one row per body per output time, ordered by time then body index)");
      }
      if (first_time_closed && body >= table.body_count) {
        fail("body " + fields[1] + " appears, but the first time lists only " +
             std::to_string(table.body_count) + " bodies");
      }
    }
    next_body = body + 1;
    BodyPose pose;
    pose.centre = {values[2], values[3], values[4]};
    pose.orientation = {values[5], values[6], values[7], values[8]};
    const double norm = quaternion_norm(pose.orientation);
    if (std::abs(norm - 1.0) > 1e-3) {
      fail("the quaternion (qw qx qy qz) has norm " + std::to_string(norm) +
           ", expected a unit quaternion");
    }
    pose.orientation = normalized(pose.orientation);
    pose.velocity = {values[9], values[10], values[11]};
    pose.angular_velocity = {values[12], values[13], values[14]};
    table.poses.push_back(pose);
  }
  if (!have_header) {
    throw std::runtime_error(path + ": empty; expected the header '" + std::string(kHeader) + "'");
  }
  if (!first_time_closed) table.body_count = next_body;
  if (!table.times.empty() && next_body != table.body_count) {
    // The last time is incomplete (being written, or the run was killed while writing it).
    table.dropped_incomplete_time = table.times.back();
    table.times.pop_back();
    table.poses.resize(table.times.size() * table.body_count);
  }
  return table;
}

std::optional<BodyPose> pose_at_time(const BodyPoseTable& table, std::uint32_t body, double time) {
  if (table.times.empty() || body >= table.body_count) return std::nullopt;
  const auto after = std::lower_bound(table.times.begin(), table.times.end(), time);
  const std::size_t upper = static_cast<std::size_t>(after - table.times.begin());
  // An exact (or round-off) match with the output time at `upper` or just before it.
  if (upper < table.times.size() && same_time(table.times[upper], time))
    return table.pose(upper, body);
  if (upper > 0 && same_time(table.times[upper - 1], time)) return table.pose(upper - 1, body);
  if (upper == 0 || upper == table.times.size()) return std::nullopt;
  const std::size_t lower = upper - 1;
  const double fraction = (time - table.times[lower]) / (table.times[upper] - table.times[lower]);
  const BodyPose& a = table.pose(lower, body);
  const BodyPose& b = table.pose(upper, body);
  const auto mix = [fraction](const Vector3& p, const Vector3& q) {
    return Vector3{p[0] + fraction * (q[0] - p[0]), p[1] + fraction * (q[1] - p[1]),
                   p[2] + fraction * (q[2] - p[2])};
  };
  BodyPose pose;
  pose.centre = mix(a.centre, b.centre);
  pose.orientation = slerp(a.orientation, b.orientation, fraction);
  pose.velocity = mix(a.velocity, b.velocity);
  pose.angular_velocity = mix(a.angular_velocity, b.angular_velocity);
  return pose;
}

}  // namespace scree::postproc
