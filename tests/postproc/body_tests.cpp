// body_poses.csv reading, derived motion (displacement, rotation angle, Euler angles) and the
// `bodies` command, on synthetic poses of known motion.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "postproc/body_poses.hpp"
#include "postproc/body_trajectory.hpp"
#include "postproc/subcommands.hpp"
#include "solver/io/atomic_file.hpp"
#include "tests/postproc/test_frames.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using namespace scree::postproc;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kHeader = "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n";

// Body 0 spins about z at `spin` rad/s while its centre moves x = 1 + 0.2 t,
// z = 0.5 - 0.1 t^2; body 1 tilts about y at 0.3 rad/s and stays put at (2, 0, 0.1).
std::string synthetic_poses(double spin, int steps, double step) {
  std::ostringstream text;
  text << kHeader << std::setprecision(17);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * step;
    const double half_spin = 0.5 * spin * t, half_tilt = 0.5 * 0.3 * t;
    text << t << ",0," << 1 + 0.2 * t << ",0," << 0.5 - 0.1 * t * t << "," << std::cos(half_spin)
         << ",0,0," << std::sin(half_spin) << ",0.2,0," << -0.2 * t << ",0,0," << spin << "\n";
    text << t << ",1,2,0,0.1," << std::cos(half_tilt) << ",0," << std::sin(half_tilt)
         << ",0,0,0,0,0,0.3,0\n";
  }
  return text.str();
}

std::string write_poses(const std::string& label, const std::string& text) {
  const std::string root = testing::scratch_directory(label);
  scree::io::write_file_atomically(root + "/body_poses.csv", text);
  return root;
}

std::string read_error(const std::string& text) {
  const std::string root = write_poses("body_bad", text);
  try {
    read_body_poses(root + "/body_poses.csv");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

// Column `name` of a CSV with a header line, as numbers.
std::vector<double> csv_column(const std::string& path, const std::string& name) {
  std::ifstream stream(path);
  std::string line;
  std::getline(stream, line);
  std::istringstream header(line);
  std::string field;
  int column = -1;
  for (int c = 0; std::getline(header, field, ','); ++c)
    if (field == name) column = c;
  REQUIRE(column >= 0);
  std::vector<double> values;
  while (std::getline(stream, line)) {
    std::istringstream row(line);
    for (int c = 0; std::getline(row, field, ','); ++c)
      if (c == column) values.push_back(std::stod(field));
  }
  return values;
}

}  // namespace

TEST_CASE("bodies: a steady spin about z gives an unwrapped yaw and the folded rotation angle",
          "[postproc][bodies]") {
  const double spin = 0.5;  // rad/s: 10 s turn the body 286 degrees
  const std::string root = write_poses("body_spin", synthetic_poses(spin, 100, 0.1));
  const BodyPoseTable table = read_body_poses(root + "/body_poses.csv");
  REQUIRE(table.body_count == 2);
  REQUIRE(table.times.size() == 101);
  const BodyTrajectory spinning = make_body_trajectory(table, 0);
  for (const BodyTrajectorySample& sample : spinning.samples) {
    const double t = sample.time;
    const double degrees = spin * t * 180.0 / kPi;
    CHECK_THAT(sample.yaw_z_degrees, WithinAbs(degrees, 1e-6));
    CHECK_THAT(sample.roll_x_degrees, WithinAbs(0.0, 1e-6));
    CHECK_THAT(sample.pitch_y_degrees, WithinAbs(0.0, 1e-6));
    // The angle of the rotation folds back past 180 degrees.
    CHECK_THAT(sample.rotation_angle_degrees,
               WithinAbs(degrees <= 180.0 ? degrees : 360.0 - degrees, 1e-6));
    CHECK_THAT(sample.displacement[0], WithinAbs(0.2 * t, 1e-12));
    CHECK_THAT(sample.displacement[2], WithinAbs(-0.1 * t * t, 1e-12));
    CHECK_THAT(sample.angular_speed, WithinAbs(spin, 1e-12));
  }
  const BodyTrajectory tilting = make_body_trajectory(table, 1);
  // 0.3 rad/s about y: pitch follows up to 90 degrees (t = 5.24 s), beyond it z-y-x angles
  // flip; check the part before.
  for (const BodyTrajectorySample& sample : tilting.samples) {
    if (sample.time > 5.0) break;
    CHECK_THAT(sample.pitch_y_degrees, WithinAbs(0.3 * sample.time * 180.0 / kPi, 1e-6));
    CHECK_THAT(sample.displacement_length, WithinAbs(0.0, 1e-15));
  }
  const BodyMotionSummary summary = summarize_body_motion(spinning);
  CHECK_THAT(summary.final_displacement, WithinAbs(std::hypot(2.0, 10.0), 1e-9));
  CHECK_THAT(summary.maximum_rotation_degrees, WithinAbs(180.0, 1.0));  // passes 180 at 6.28 s
  CHECK(summary.path_length > summary.final_displacement);
  // Turned: the whole 0.5 rad/s x 10 s = 286.5 degrees, past the folded 180.
  CHECK_THAT(summary.turned_degrees, WithinAbs(0.5 * 10.0 * 180.0 / kPi, 1e-6));
  CHECK_THAT(spinning.samples[50].turned_degrees, WithinAbs(0.5 * 5.0 * 180.0 / kPi, 1e-6));
}

TEST_CASE("bodies: poses between output times are interpolated (slerp), outside are refused",
          "[postproc][bodies]") {
  const std::string root = write_poses("body_between", synthetic_poses(0.5, 10, 0.1));
  const BodyPoseTable table = read_body_poses(root + "/body_poses.csv");
  const auto exact = pose_at_time(table, 0, 0.3);
  REQUIRE(exact);
  CHECK_THAT(exact->centre[0], WithinAbs(1.06, 1e-12));
  const auto between = pose_at_time(table, 0, 0.35);
  REQUIRE(between);
  // Spin about z: slerp is exact for a constant rate, the angle at 0.35 s is 0.175 rad.
  CHECK_THAT(rotation_angle(between->orientation), WithinAbs(0.175, 1e-9));
  CHECK_THAT(between->centre[0], WithinAbs(1.07, 1e-12));
  CHECK_FALSE(pose_at_time(table, 0, 1.5));
  CHECK_FALSE(pose_at_time(table, 0, -0.1));
  CHECK_FALSE(pose_at_time(table, 2, 0.3));
}

TEST_CASE("bodies: body_poses.csv is checked line by line", "[postproc][bodies]") {
  CHECK_THAT(read_error("time,body,x\n0,0,1\n"), Contains("the header is"));
  CHECK_THAT(read_error(std::string(kHeader) + "0,0,1,0,0,1,0,0,0,0,0,0,0,0\n"),
             Contains(":2: 14 columns"));
  // Body 1 missing at the second time.
  CHECK_THAT(read_error(std::string(kHeader) +
                        "0,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n0,1,1,0,0,1,0,0,0,0,0,0,0,0,0\n"
                        "1,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n2,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n"),
             Contains(":5: the time before 2 lists 1 bodies"));
  CHECK_THAT(read_error(std::string(kHeader) +
                        "1,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n0.5,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n"),
             Contains(":3: time 0.5 does not increase"));
  CHECK_THAT(read_error(std::string(kHeader) + "0,0,1,0,0,0.9,0,0,0,0,0,0,0,0,0\n"),
             Contains("norm 0.9"));
  CHECK_THAT(read_error(std::string(kHeader) + "0,0,1,0,0,1,0,0,0,0,0,0,0,0,x\n"),
             Contains(":2: column 15: 'x' is not a number"));
  CHECK_THAT(read_error(std::string(kHeader) + "0,1,1,0,0,1,0,0,0,0,0,0,0,0,0\n"),
             Contains("expected body 0"));
  CHECK_THAT(read_error("time,body,x"), Contains("no complete line"));
}

TEST_CASE("bodies: rows a running solver is still writing are left out", "[postproc][bodies]") {
  const std::string two_times = std::string(kHeader) +
                                "0,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n0,1,2,0,0,1,0,0,0,0,0,0,0,0,0\n"
                                "1,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n1,1,2,0,0,1,0,0,0,0,0,0,0,0,0\n";
  // The third time has body 0 only, and body 1's row is half written (no newline).
  const std::string root =
      write_poses("body_running", two_times + "2,0,1,0,0,1,0,0,0,0,0,0,0,0,0\n2,1,2,0,0,1,0");
  const BodyPoseTable table = read_body_poses(root + "/body_poses.csv");
  CHECK(table.body_count == 2);
  REQUIRE(table.times.size() == 2);
  CHECK(table.poses.size() == 4);
  CHECK(table.dropped_incomplete_time == 2.0);
  const BodyPoseTable complete =
      read_body_poses(write_poses("body_complete", two_times) + "/body_poses.csv");
  CHECK(complete.times.size() == 2);
  CHECK(complete.dropped_incomplete_time < 0.0);
}

TEST_CASE("bodies: the command writes per-body CSV, the summary and the plot",
          "[postproc][bodies]") {
  const std::string root = write_poses("body_command", synthetic_poses(0.5, 40, 0.05));
  REQUIRE(run_bodies_command({root, "--bodies", "1"}) == 0);
  const std::string destination = root + "/bodies";
  CHECK(std::filesystem::exists(destination + "/body_000001.csv"));
  CHECK_FALSE(std::filesystem::exists(destination + "/body_000000.csv"));
  CHECK(std::filesystem::file_size(destination + "/trajectories.png") > 5000);

  REQUIRE(run_bodies_command({root, "--output", root + "/all", "--no-plot"}) == 0);
  const std::vector<double> yaw = csv_column(root + "/all/body_000000.csv", "yaw_z_deg");
  const std::vector<double> time = csv_column(root + "/all/body_000000.csv", "time");
  REQUIRE(yaw.size() == 41);
  CHECK_THAT(yaw.back(), WithinAbs(0.5 * time.back() * 180.0 / kPi, 1e-6));
  const std::vector<double> moved = csv_column(root + "/all/summary.csv", "final_displacement");
  REQUIRE(moved.size() == 2);
  CHECK_THAT(moved[0], WithinAbs(std::hypot(0.4, 0.4), 1e-9));  // t = 2: dx 0.4, dz -0.4
  CHECK_THAT(moved[1], WithinAbs(0.0, 1e-12));
  CHECK_FALSE(std::filesystem::exists(root + "/all/trajectories.png"));

  CHECK_THROWS_WITH(run_bodies_command({root, "--bodies", "0,7"}),
                    Contains("body 7 is not in body_poses.csv"));
  const std::string empty = testing::scratch_directory("body_none");
  CHECK_THROWS_WITH(run_bodies_command({empty}), Contains("body_poses.csv does not exist"));
}
