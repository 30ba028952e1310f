// Derived quantities of one body's motion from body_poses.csv, per output time, and what the
// `bodies` command writes from them:
//   displacement   centre(t) - centre(t0) and its length (m), t0 the table's first time;
//   rotation angle the angle of q(t) whatever its axis (degrees, 0 .. 180);
//   turned         the rotation travelled since t0: the sum of the angles between consecutive
//                  output orientations (degrees, never decreasing: a boulder rolling 2.5 turns
//                  has turned 900 degrees; a turn of more than 180 degrees between two output
//                  times is undercounted);
//   Euler angles   z-y-x (R = Rz(yaw) Ry(pitch) Rx(roll)) of q(t), degrees; roll and yaw are
//                  unwrapped in time (a jump of more than 180 degrees between two output times
//                  is taken as a wrap through +-180), so a body spinning steadily about z gives
//                  a straight yaw line instead of a saw tooth; pitch stays in [-90, 90];
//   speeds         |velocity| (m/s) and |angular velocity| (rad/s).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postproc/body_poses.hpp"

namespace scree::postproc {

struct BodyTrajectorySample {
  double time = 0.0;
  BodyPose pose;
  Vector3 displacement = {0, 0, 0};
  double displacement_length = 0.0;
  double rotation_angle_degrees = 0.0;
  double turned_degrees = 0.0;
  double roll_x_degrees = 0.0, pitch_y_degrees = 0.0, yaw_z_degrees = 0.0;
  double speed = 0.0, angular_speed = 0.0;
};

struct BodyTrajectory {
  std::uint32_t body = 0;
  std::string name;  // from the case's bodies.txt, empty when unknown
  std::vector<BodyTrajectorySample> samples;
};

struct BodyMotionSummary {
  std::uint32_t body = 0;
  std::string name;
  Vector3 start = {0, 0, 0}, end = {0, 0, 0};  // centre at the first and last time (m)
  double final_displacement = 0.0;             // |end - start| (m)
  double maximum_displacement = 0.0;           // largest |centre(t) - start| (m)
  double path_length = 0.0;                    // sum of |centre(t_k+1) - centre(t_k)| (m)
  double maximum_speed = 0.0;                  // m/s
  double final_rotation_degrees = 0.0;
  double maximum_rotation_degrees = 0.0;
  double turned_degrees = 0.0;         // rotation travelled over the whole run
  double maximum_angular_speed = 0.0;  // rad/s
};

BodyTrajectory make_body_trajectory(const BodyPoseTable& table, std::uint32_t body);
BodyMotionSummary summarize_body_motion(const BodyTrajectory& trajectory);

// One body's CSV (written atomically), header:
// time,x,y,z,dx,dy,dz,displacement,qw,qx,qy,qz,rotation_angle_deg,turned_deg,roll_x_deg,
// pitch_y_deg,yaw_z_deg,vx,vy,vz,speed,wx,wy,wz,angular_speed
void write_body_trajectory_csv(const std::string& path, const BodyTrajectory& trajectory);

// The summary as CSV (one row per body, header
// body,name,x0,y0,z0,x1,y1,z1,final_displacement,maximum_displacement,path_length,
// maximum_speed,final_rotation_deg,maximum_rotation_deg,turned_deg,maximum_angular_speed) and as
// a table
// for a terminal.
void write_body_summary_csv(const std::string& path,
                            const std::vector<BodyMotionSummary>& summaries);
std::string format_body_summary(const std::vector<BodyMotionSummary>& summaries);

}  // namespace scree::postproc
