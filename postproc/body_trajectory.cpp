#include "postproc/body_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// `angle` (degrees) shifted by a multiple of 360 to be within 180 of `previous`.
double unwrapped(double angle, double previous) {
  return angle - 360.0 * std::round((angle - previous) / 360.0);
}

Vector3 difference(const Vector3& a, const Vector3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

}  // namespace

BodyTrajectory make_body_trajectory(const BodyPoseTable& table, std::uint32_t body) {
  BodyTrajectory trajectory;
  trajectory.body = body;
  trajectory.samples.reserve(table.times.size());
  for (std::size_t t = 0; t < table.times.size(); ++t) {
    BodyTrajectorySample sample;
    sample.time = table.times[t];
    sample.pose = table.pose(t, body);
    sample.displacement = difference(sample.pose.centre, table.pose(0, body).centre);
    sample.displacement_length = vector_length(sample.displacement);
    sample.rotation_angle_degrees = rotation_angle(sample.pose.orientation) * kDegreesPerRadian;
    const EulerAngles angles = euler_angles_zyx(sample.pose.orientation);
    sample.roll_x_degrees = angles.roll_x * kDegreesPerRadian;
    sample.pitch_y_degrees = angles.pitch_y * kDegreesPerRadian;
    sample.yaw_z_degrees = angles.yaw_z * kDegreesPerRadian;
    if (!trajectory.samples.empty()) {
      const BodyTrajectorySample& previous = trajectory.samples.back();
      sample.roll_x_degrees = unwrapped(sample.roll_x_degrees, previous.roll_x_degrees);
      sample.yaw_z_degrees = unwrapped(sample.yaw_z_degrees, previous.yaw_z_degrees);
      sample.turned_degrees =
          previous.turned_degrees +
          angle_between(previous.pose.orientation, sample.pose.orientation) * kDegreesPerRadian;
    }
    sample.speed = vector_length(sample.pose.velocity);
    sample.angular_speed = vector_length(sample.pose.angular_velocity);
    trajectory.samples.push_back(sample);
  }
  return trajectory;
}

BodyMotionSummary summarize_body_motion(const BodyTrajectory& trajectory) {
  BodyMotionSummary summary;
  summary.body = trajectory.body;
  summary.name = trajectory.name;
  if (trajectory.samples.empty()) return summary;
  summary.start = trajectory.samples.front().pose.centre;
  summary.end = trajectory.samples.back().pose.centre;
  summary.final_displacement = trajectory.samples.back().displacement_length;
  summary.final_rotation_degrees = trajectory.samples.back().rotation_angle_degrees;
  summary.turned_degrees = trajectory.samples.back().turned_degrees;
  for (std::size_t k = 0; k < trajectory.samples.size(); ++k) {
    const BodyTrajectorySample& sample = trajectory.samples[k];
    summary.maximum_displacement =
        std::max(summary.maximum_displacement, sample.displacement_length);
    summary.maximum_speed = std::max(summary.maximum_speed, sample.speed);
    summary.maximum_rotation_degrees =
        std::max(summary.maximum_rotation_degrees, sample.rotation_angle_degrees);
    summary.maximum_angular_speed = std::max(summary.maximum_angular_speed, sample.angular_speed);
    if (k > 0) {
      summary.path_length +=
          vector_length(difference(sample.pose.centre, trajectory.samples[k - 1].pose.centre));
    }
  }
  return summary;
}

void write_body_trajectory_csv(const std::string& path, const BodyTrajectory& trajectory) {
  std::ostringstream text;
  text << "time,x,y,z,dx,dy,dz,displacement,qw,qx,qy,qz,rotation_angle_deg,turned_deg,"
          "roll_x_deg,pitch_y_deg,yaw_z_deg,vx,vy,vz,speed,wx,wy,wz,angular_speed\n"
       << std::setprecision(10);
  for (const BodyTrajectorySample& s : trajectory.samples) {
    const BodyPose& p = s.pose;
    text << s.time << ',' << p.centre[0] << ',' << p.centre[1] << ',' << p.centre[2] << ','
         << s.displacement[0] << ',' << s.displacement[1] << ',' << s.displacement[2] << ','
         << s.displacement_length << ',' << p.orientation[0] << ',' << p.orientation[1] << ','
         << p.orientation[2] << ',' << p.orientation[3] << ',' << s.rotation_angle_degrees << ','
         << s.turned_degrees << ',' << s.roll_x_degrees << ',' << s.pitch_y_degrees << ','
         << s.yaw_z_degrees << ',' << p.velocity[0] << ',' << p.velocity[1] << ',' << p.velocity[2]
         << ',' << s.speed << ',' << p.angular_velocity[0] << ',' << p.angular_velocity[1] << ','
         << p.angular_velocity[2] << ',' << s.angular_speed << '\n';
  }
  io::write_file_atomically(path, text.str());
}

void write_body_summary_csv(const std::string& path,
                            const std::vector<BodyMotionSummary>& summaries) {
  std::ostringstream text;
  text << "body,name,x0,y0,z0,x1,y1,z1,final_displacement,maximum_displacement,path_length,"
          "maximum_speed,final_rotation_deg,maximum_rotation_deg,turned_deg,maximum_angular_speed\n"
       << std::setprecision(10);
  for (const BodyMotionSummary& s : summaries) {
    std::string name = s.name;
    std::replace(name.begin(), name.end(), ',', ';');  // keep the CSV's columns
    text << s.body << ',' << name << ',' << s.start[0] << ',' << s.start[1] << ',' << s.start[2]
         << ',' << s.end[0] << ',' << s.end[1] << ',' << s.end[2] << ',' << s.final_displacement
         << ',' << s.maximum_displacement << ',' << s.path_length << ',' << s.maximum_speed << ','
         << s.final_rotation_degrees << ',' << s.maximum_rotation_degrees << ',' << s.turned_degrees
         << ',' << s.maximum_angular_speed << '\n';
  }
  io::write_file_atomically(path, text.str());
}

std::string format_body_summary(const std::vector<BodyMotionSummary>& summaries) {
  std::ostringstream text;
  text << std::left << std::setw(6) << "body" << std::setw(16) << "name" << std::right
       << std::setw(12) << "moved (m)" << std::setw(12) << "max (m)" << std::setw(12) << "path (m)"
       << std::setw(13) << "max |v| m/s" << std::setw(12) << "turned deg" << std::setw(14)
       << "max |w| rad/s"
       << "\n";
  text << std::fixed;
  for (const BodyMotionSummary& s : summaries) {
    text << std::left << std::setw(6) << s.body << std::setw(16)
         << (s.name.empty() ? std::string("-") : s.name.substr(0, 15)) << std::right
         << std::setprecision(4) << std::setw(12) << s.final_displacement << std::setw(12)
         << s.maximum_displacement << std::setw(12) << s.path_length << std::setw(13)
         << s.maximum_speed << std::setprecision(2) << std::setw(12) << s.turned_degrees
         << std::setprecision(4) << std::setw(14) << s.maximum_angular_speed << "\n";
  }
  return text.str();
}

}  // namespace scree::postproc
