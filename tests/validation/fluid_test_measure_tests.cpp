// The Taylor-Green and rotating-patch measures on frames made here with known answers: exact
// viscous decay, a rigidly rotated lattice (area kept, no clumps), a lattice with a hole (the
// hole is lost area), and the nearest-neighbour distances with periodic images.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "solver/io/frame.hpp"
#include "validation/measure.hpp"
#include "validation/measures/plane_particles.hpp"
#include "validation/measures/rotating_patch_shape.hpp"
#include "validation/measures/taylor_green_energy.hpp"

namespace {

namespace fs = std::filesystem;
using scree::validation::MeasureRequest;
using scree::validation::MeasureResult;

struct Particle {
  double x, z;
  float u, w;
};

scree::io::Frame plane_frame(double time, const std::vector<Particle>& particles) {
  scree::io::Frame frame;
  frame.time = time;
  frame.dimensions = 2;
  frame.particle_count = particles.size();
  std::vector<std::uint32_t> id, kind(particles.size(), 0);
  std::vector<double> position;
  std::vector<float> velocity, density(particles.size(), 1.0f);
  for (const Particle& p : particles) {
    id.push_back(static_cast<std::uint32_t>(id.size()));
    position.insert(position.end(), {p.x, 0.0, p.z});
    velocity.insert(velocity.end(), {p.u, 0.0f, p.w});
  }
  frame.add_field("id", 1, id);
  frame.add_field("kind", 1, kind);
  frame.add_field("position", 3, position);
  frame.add_field("velocity", 3, velocity);
  frame.add_field("density", 1, density);
  return frame;
}

MeasureRequest request_for(const std::string& name, const std::vector<scree::io::Frame>& frames,
                           double dp) {
  const fs::path folder = fs::current_path() / ("fluid_measure_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder / "frames");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    scree::io::Frame frame = frames[i];
    frame.frame_index = i;
    scree::io::write_frame((folder / "frames" / scree::io::frame_file_name(i)).string(), frame);
  }
  MeasureRequest request;
  request.output_directory = folder.string();
  request.parameters.dimensions = 2;
  request.parameters.dp = dp;
  request.parameters.hdp = 2.0;
  request.parameters.smoothing_length = 2.0 * dp;
  request.parameters.fluid_particle_mass = dp * dp;
  request.parameters.domain_min = {0, 0, 0};
  request.parameters.domain_max = {1, 0, 1};
  request.parameters.periodic = {true, false, true};
  return request;
}

double value_of(const MeasureResult& result, const std::string& name) {
  for (const auto& [key, value] : result.values)
    if (key == name) return value;
  FAIL("no value " << name);
  return 0;
}

bool has_value(const MeasureResult& result, const std::string& name) {
  for (const auto& entry : result.values)
    if (entry.first == name) return true;
  return false;
}

// The Taylor-Green field of cases/taylor_green on an n x n lattice of the unit square, scaled by
// `factor`.
std::vector<Particle> taylor_green_lattice(int n, double factor) {
  std::vector<Particle> particles;
  const double dp = 1.0 / n;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dp, z = (k + 0.5) * dp;
      particles.push_back(
          {x, z, static_cast<float>(-factor * std::cos(2 * M_PI * x) * std::sin(2 * M_PI * z)),
           static_cast<float>(factor * std::sin(2 * M_PI * x) * std::cos(2 * M_PI * z))});
    }
  return particles;
}

}  // namespace

TEST_CASE("nearest-neighbour distances see the periodic images", "[validation][measures]") {
  using scree::validation::nearest_neighbour_distances;
  std::vector<std::array<double, 2>> lattice;
  for (int k = 0; k < 10; ++k)
    for (int i = 0; i < 10; ++i) lattice.push_back({(i + 0.5) * 0.1, (k + 0.5) * 0.1});
  for (double d : nearest_neighbour_distances(lattice, 0.15, {0, 0}, {1, 1}))
    CHECK(d == Approx(0.1));
  for (double d : nearest_neighbour_distances(lattice, 0.15, {0, 0}, {0, 0}))
    CHECK(d == Approx(0.1));
  // Two points across the periodic seam: 0.1 apart through it, 0.9 (capped) without.
  const std::vector<std::array<double, 2>> seam = {{0.05, 0.5}, {0.95, 0.5}};
  CHECK(nearest_neighbour_distances(seam, 0.15, {0, 0}, {1, 0})[0] == Approx(0.1));
  CHECK(nearest_neighbour_distances(seam, 0.15, {0, 0}, {0, 0})[0] == Approx(0.15));
  const auto disorder = scree::validation::disorder_statistics({0.1, 0.04, 0.1, 0.1}, 0.1);
  CHECK(disorder.close_fraction == Approx(0.25));
  CHECK(disorder.minimum == Approx(0.4));
}

TEST_CASE("taylor_green_energy: the exact decay gives no error", "[validation][measures]") {
  const double b = -8.0 * M_PI * M_PI / 100.0;
  std::vector<scree::io::Frame> frames;
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0})
    frames.push_back(plane_frame(t, taylor_green_lattice(20, std::exp(b * t))));
  MeasureRequest request = request_for("tg_exact", frames, 0.05);
  request.options["re"] = "100";
  const MeasureResult result = scree::validation::measure_taylor_green_energy(request);
  CHECK(value_of(result, "energy_error_t05") < 1e-6);
  CHECK(value_of(result, "energy_error_t1") < 1e-6);
  CHECK_FALSE(has_value(result, "energy_error_t2"));  // past the last frame
  CHECK(std::abs(value_of(result, "decay_rate_error")) < 1e-5);
  CHECK(value_of(result, "disorder_close_fraction") == 0.0);
  CHECK(value_of(result, "disorder_spread") == Approx(0.0).margin(1e-9));

  // Energy 10 % low at t = 1: a relative error of 0.1.
  frames.back() = plane_frame(1.0, taylor_green_lattice(20, std::exp(b) * std::sqrt(0.9)));
  MeasureRequest low = request_for("tg_low", frames, 0.05);
  low.options["re"] = "100";
  CHECK(value_of(scree::validation::measure_taylor_green_energy(low), "energy_error_t1") ==
        Approx(0.1).epsilon(1e-5));
}

TEST_CASE("rotating_patch_shape: a rotated lattice keeps its area, a hole is lost area",
          "[validation][measures]") {
  const int n = 40;
  const double dp = 1.0 / n;
  std::vector<Particle> square, rotated, holed;
  const double angle = 0.5;  // rad
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dp - 0.5, z = (k + 0.5) * dp - 0.5;
      square.push_back({x + 0.5, z + 0.5, static_cast<float>(z), static_cast<float>(-x)});
      const double xr = std::cos(angle) * x + std::sin(angle) * z;
      const double zr = -std::sin(angle) * x + std::cos(angle) * z;
      rotated.push_back({xr + 0.5, zr + 0.5, static_cast<float>(zr), static_cast<float>(-xr)});
      // A hole of 6 x 6 particles in the middle (36 dp^2 of 1600 dp^2).
      if (std::abs(i - n / 2 + 0.5) < 3 && std::abs(k - n / 2 + 0.5) < 3) continue;
      holed.push_back(square.back());
    }
  MeasureRequest request =
      request_for("patch", {plane_frame(0, square), plane_frame(1, rotated)}, dp);
  request.parameters.periodic = {false, false, false};
  const MeasureResult kept = scree::validation::measure_rotating_patch_shape(request);
  CHECK(std::abs(value_of(kept, "area_change")) < 0.005);
  CHECK(value_of(kept, "disorder_close_fraction_max") == 0.0);
  CHECK(std::abs(value_of(kept, "energy_change")) < 1e-6);
  CHECK(value_of(kept, "energy_increase_max") < 1e-6);

  MeasureRequest hole =
      request_for("patch_hole", {plane_frame(0, square), plane_frame(1, holed)}, dp);
  hole.parameters.periodic = {false, false, false};
  const MeasureResult lost = scree::validation::measure_rotating_patch_shape(hole);
  // The hole's 36 dp^2 less about half a dp around its rim: roughly -0.015 to -0.025.
  CHECK(value_of(lost, "area_change") < -0.012);
  CHECK(value_of(lost, "area_change") > -0.03);
}
