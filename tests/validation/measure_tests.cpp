// scree-measure's measures on frames made here with known answers: a fluid block whose front
// and column height are set, and a falling block whose mechanical energy is known.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "solver/io/frame.hpp"
#include "solver/physics/particle_kind.hpp"
#include "validation/measure.hpp"
#include "validation/measures/body_trajectories.hpp"
#include "validation/measures/dambreak2d_front.hpp"
#include "validation/measures/mechanical_energy.hpp"
#include "validation/measures/spheric_probes.hpp"

namespace {

namespace fs = std::filesystem;
using scree::validation::MeasureRequest;

// A 2D block of fluid particles (x, z) on the lattice of dp: nx x nz from the origin, moving
// with velocity (u, 0, w), plus `extra` particles written as they are.
scree::io::Frame block_frame(double time, double dp, int nx, int nz, float u, float w,
                             double z_offset = 0.0) {
  scree::io::Frame frame;
  frame.time = time;
  frame.dimensions = 2;
  std::vector<std::uint32_t> kind, id;
  std::vector<double> position;
  std::vector<float> velocity;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      kind.push_back(0);
      id.push_back(std::uint32_t(id.size()));
      position.insert(position.end(), {(i + 0.5) * dp, 0.0, (k + 0.5) * dp + z_offset});
      velocity.insert(velocity.end(), {u, 0.0f, w});
    }
  frame.particle_count = kind.size();
  frame.add_field("id", 1, id);
  frame.add_field("kind", 1, kind);
  frame.add_field("position", 3, position);
  frame.add_field("velocity", 3, velocity);
  frame.add_field("density", 1, std::vector<float>(kind.size(), 1000.0f));
  return frame;
}

MeasureRequest request_for(const fs::path& root, double dp) {
  MeasureRequest request;
  request.output_directory = (root / "out").string();
  request.parameters.dp = dp;
  request.parameters.dimensions = 2;
  request.parameters.fluid_particle_mass = 1000.0 * dp * dp;
  return request;
}

void write_csv(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace

TEST_CASE("dambreak2d_front reads the front and the column of a known block",
          "[unit][validation]") {
  const fs::path root = fs::current_path() / "measure_front";
  fs::remove_all(root);
  fs::create_directories(root / "out" / "frames");
  const double a = 0.05715, dp = a / 20;
  // Frame k: a block 20 + 10 k particles long and 40 - 5 k high; the time puts it at T = k.
  const double time_scale = std::sqrt(2.0 * 9.81 / a);
  for (int k = 0; k < 4; ++k)
    scree::io::write_frame((root / "out" / "frames" / scree::io::frame_file_name(k)).string(),
                           block_frame(k / time_scale, dp, 20 + 10 * k, 40 - 5 * k, 0, 0));
  // Z at T = k is (20 + 10 k - 0.5) dp / a (the last particle's centre); the reference says
  // 10 % more at T = 1 and exactly that at T = 2 and 3.
  auto front = [&](int k) { return (20 + 10 * k - 0.5) * dp / a; };
  write_csv(root / "front.csv", "T,Z\n1," + std::to_string(1.1 * front(1)) + "\n2," +
                                    std::to_string(front(2)) + "\n3," + std::to_string(front(3)) +
                                    "\n");
  // H / 2a at tau = T / sqrt(2) is (40 - 5 k) dp / 2a (top centre + dp / 2).
  write_csv(root / "height.csv", "tau,H\n" + std::to_string(2.0 / std::sqrt(2.0)) + "," +
                                     std::to_string((40 - 10) * dp / (2 * a) * 0.95) + "\n");
  MeasureRequest request = request_for(root, dp);
  request.options = {{"a", std::to_string(a)},
                     {"front-reference", (root / "front.csv").string()},
                     {"height-reference", (root / "height.csv").string()}};
  const auto result = scree::validation::measure_dambreak2d_front(request);
  auto value = [&](const std::string& name) {
    for (const auto& [key, number] : result.values)
      if (key == name) return number;
    FAIL("no value " << name);
    return 0.0;
  };
  CHECK(value("front_error_early") == Approx(1.0 - 1.0 / 1.1).epsilon(1e-4));
  CHECK(value("front_error_late") == Approx(0.0).margin(1e-5));
  CHECK(value("height_error_max") == Approx(1.0 / 0.95 - 1.0).epsilon(1e-4));
}

TEST_CASE("mechanical_energy sees energy created from nothing", "[unit][validation]") {
  const fs::path root = fs::current_path() / "measure_energy";
  fs::remove_all(root);
  fs::create_directories(root / "out" / "frames");
  const double dp = 0.01;
  // A block at rest, then the same block 1 dp higher and moving at 1 m/s: energy grew by
  // m g dp + m / 2 per particle.
  scree::io::write_frame((root / "out" / "frames" / scree::io::frame_file_name(0)).string(),
                         block_frame(0.0, dp, 10, 10, 0, 0));
  scree::io::write_frame((root / "out" / "frames" / scree::io::frame_file_name(1)).string(),
                         block_frame(0.1, dp, 10, 10, 0, 1.0f, dp));
  MeasureRequest request = request_for(root, dp);
  const auto result = scree::validation::measure_mechanical_energy(request);
  // PE0 = sum m g (z - z_min) = m g dp (0 + 1 + ... + 9) x 10 columns = 450 m g dp
  const double m = request.parameters.fluid_particle_mass, g = 9.81;
  const double potential0 = 450.0 * m * g * dp;
  const double growth = 100.0 * (m * g * dp + 0.5 * m) / potential0;
  CHECK(result.values[0].first == "energy_growth");
  CHECK(result.values[0].second == Approx(growth).epsilon(1e-6));
}

TEST_CASE("body_trajectories: each body, or the centroid of a debris field", "[unit][validation]") {
  const fs::path root = fs::current_path() / "measure_bodies";
  fs::remove_all(root);
  fs::create_directories(root / "out");
  // Body 0 moves +x at 1 m/s, body 1 stays at (1, 0, 0): the centroid moves at 0.5 m/s.
  std::string text = "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n";
  for (int step = 0; step <= 10; ++step) {
    const double t = 0.1 * step;
    text += std::to_string(t) + ",0," + std::to_string(t) + ",0,0,1,0,0,0,1,0,0,0,0,0\n";
    text += std::to_string(t) + ",1,1,0,0,1,0,0,0,0,0,0,0,0,0\n";
  }
  write_csv(root / "out" / "body_poses.csv", text);
  MeasureRequest request = request_for(root, 0.01);
  request.options["samples"] = "11";
  const auto each = scree::validation::measure_body_trajectories(request);
  const auto value = [](const scree::validation::MeasureResult& result, const std::string& name) {
    for (const auto& [key, number] : result.values)
      if (key == name) return number;
    FAIL("no value " << name);
    return 0.0;
  };
  CHECK(value(each, "displacement_0") == Approx(1.0));
  CHECK(value(each, "displacement_1") == Approx(0.0).margin(1e-12));
  CHECK(value(each, "speed_max_0") == Approx(1.0));
  request.options["bodies"] = "centroid";
  const auto centroid = scree::validation::measure_body_trajectories(request);
  CHECK(value(centroid, "displacement_0") == Approx(0.5));
  CHECK(value(centroid, "bodies") == 2.0);
  const auto& rows = centroid.series.at(0).second.rows;
  REQUIRE(rows.size() == 11);
  CHECK(rows[4][2] == Approx(0.5 * (0.4 + 1.0)));  // x of the centroid at t = 0.4
  CHECK(rows[4][1] == 0.0);                        // one trajectory, as body 0
}

TEST_CASE("windowed_peak: the largest centred moving average", "[unit][validation]") {
  // A one-sample spike of 10 on zeros sampled every 1 ms: a +-2 ms window averages it over 5.
  std::vector<double> times, values;
  for (int k = 0; k <= 100; ++k) {
    times.push_back(0.001 * k);
    values.push_back(k == 50 ? 10.0 : 0.0);
  }
  CHECK(scree::validation::windowed_peak(times, values, 0.0) == Approx(10.0));
  CHECK(scree::validation::windowed_peak(times, values, 0.0021) == Approx(2.0));
  // A plateau of 3 wider than the window keeps its height.
  for (int k = 20; k <= 40; ++k) values[k] = 3.0;
  CHECK(scree::validation::windowed_peak(times, values, 0.0021) == Approx(3.0));
}
