// "<output>/body_poses.csv": the pose of every rigid body at every output time, for postproc and
// for users (docs/formats.md, "Body poses"):
//   time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz
// one row per body per output, ordered by time then body; centre of mass (m), unit quaternion
// from the pose at t = 0, velocity of the centre (m/s), angular velocity (rad/s, world frame).
// Rows are appended and flushed to disk at each output (fsync), so a crash loses at most the
// output being written; a restart first drops the rows after its restart time.
#pragma once

#include <filesystem>
#include <string>

#include "solver/bodies/body_system.hpp"

namespace scree {

class BodyPoseLog {
 public:
  explicit BodyPoseLog(std::filesystem::path path) : path_(std::move(path)) {}
  // Keeps the header and the rows with time <= `time` (atomic rewrite).
  void truncate_after(double time) const;
  // Appends one row per body at `time`.
  void append(double time, const bodies::BodySystem& bodies) const;

 private:
  std::filesystem::path path_;
};

}  // namespace scree
