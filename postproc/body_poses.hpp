// The body poses a solver run writes, OUTPUT_DIR/body_poses.csv (docs/formats.md):
//   time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz
// one row per body per output time, ordered by time then body index; centre of mass (m), unit
// quaternion (w first) from the pose at t = 0 to the pose at `time`, velocity of the centre
// (m/s), angular velocity (rad/s, world frame).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "postproc/rotation.hpp"

namespace scree::postproc {

struct BodyPose {
  Vector3 centre = {0, 0, 0};
  Quaternion orientation = {1, 0, 0, 0};
  Vector3 velocity = {0, 0, 0};
  Vector3 angular_velocity = {0, 0, 0};
};

struct BodyPoseTable {
  std::string source;  // the file read, for messages
  std::uint32_t body_count = 0;
  std::vector<double> times;    // ascending output times (s)
  std::vector<BodyPose> poses;  // times.size() x body_count, time-major
  // The time of a last, incomplete group of rows that was left out (a running or killed
  // solver), or a negative value when none was.
  double dropped_incomplete_time = -1.0;

  const BodyPose& pose(std::size_t time_index, std::uint32_t body) const {
    return poses[time_index * body_count + body];
  }
};

// "OUTPUT_DIR/body_poses.csv"
std::string body_poses_path(const std::string& output_directory);

// Strict reader: the header must be the one above; every time must list bodies 0 .. B-1 in
// order with the same B; times must increase; quaternions must have |q| within 1e-3 of 1 (they
// are normalised). Throws std::runtime_error naming the file and line and what to fix. Rows
// still being written by a running solver are left out, not refused: a last line without its
// newline, and a last time listing fewer bodies than the first (dropped_incomplete_time).
BodyPoseTable read_body_poses(const std::string& path);

// The pose of `body` at `time`: the row's pose when `time` is an output time (within 1e-9 s
// relative), else linear interpolation of centre and velocities and slerp of the orientation
// between the two output times around it. Empty when `time` is outside the table's times.
std::optional<BodyPose> pose_at_time(const BodyPoseTable& table, std::uint32_t body, double time);

}  // namespace scree::postproc
