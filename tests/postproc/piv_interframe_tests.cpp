// PIV inter-frame averaging (piv_time_average.hpp): the trapezoidal time average over
// [t, t + DT], validity only where valid in every frame, and `piv --interframe-time`.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "postproc/particle_view.hpp"
#include "postproc/piv_field.hpp"
#include "postproc/piv_files.hpp"
#include "postproc/piv_time_average.hpp"
#include "postproc/pvd_collection.hpp"
#include "postproc/subcommands.hpp"
#include "solver/io/case_parameters.hpp"
#include "tests/postproc/test_frames.hpp"

using namespace scree;
using namespace scree::postproc;
using namespace scree::postproc::testing;

namespace {

constexpr double kDp = 0.01;
constexpr double kStep = 0.01;  // s between frames

io::CaseParameters block_parameters() {
  io::CaseParameters parameters;
  parameters.dimensions = 3;
  parameters.dp = kDp;
  parameters.smoothing_length = 2.0 * kDp;
  parameters.reference_density = 1000.0;
  parameters.fluid_particle_mass = 1000.0 * kDp * kDp * kDp;
  parameters.boundary_particle_mass = parameters.fluid_particle_mass;
  parameters.domain_min = {-0.1, -0.1, -0.1};
  parameters.domain_max = {0.4, 0.1, 0.4};
  parameters.speed_of_sound = 10.0;
  return parameters;
}

// Uniform horizontal flow u(t) = 0.3 + 2 t + 40 t^2 (curved, so the rule shows), w = -0.1,
// filling x, z in [0, 0.3]; at `dry_time` the part x > 0.2 is empty (a passing bubble).
double u_at(double t) {
  return 0.3 + 2.0 * t + 40.0 * t * t;
}

io::Frame block_frame(double time, std::uint64_t index, double dry_time) {
  std::vector<TestParticle> particles;
  for (int i = 0; i < 30; ++i)
    for (int j = -3; j < 3; ++j)
      for (int k = 0; k < 30; ++k) {
        TestParticle particle;
        particle.position = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        if (std::abs(time - dry_time) < 1e-12 && particle.position[0] > 0.2) continue;
        particle.velocity = {float(u_at(time)), 0.0f, -0.1f};
        particles.push_back(particle);
      }
  return make_frame(particles, time, index);
}

PivPlane block_plane() {
  PivPlane plane;
  plane.origin = {0.0, 0.0, 0.0};
  plane.axis1 = {0.3, 0.0, 0.0};
  plane.axis2 = {0.0, 0.0, 0.3};
  plane.window = 0.04;
  plane.spacing = 0.02;
  plane.thickness = 0.02;
  return plane;
}

}  // namespace

TEST_CASE("piv interframe: intervals hold the frames in [t, t + DT]", "[postproc][piv]") {
  const std::vector<double> times = {0.0, 0.01, 0.02, 0.03, 0.05};
  const auto intervals = interframe_intervals(times, 0.02);
  REQUIRE(intervals.size() == 5);
  CHECK(intervals[0].last == 2);  // 0, 0.01, 0.02 (0.02 is the end, inside)
  CHECK(intervals[1].last == 3);
  CHECK(intervals[2].last == 3);  // 0.02 .. 0.04 holds 0.02, 0.03
  CHECK(intervals[2].complete);
  CHECK(intervals[3].last == 4);  // 0.03 .. 0.05
  CHECK(intervals[3].complete);
  CHECK_FALSE(intervals[4].complete);  // 0.05 .. 0.07 goes past the run
  CHECK_THROWS_AS(interframe_intervals(times, -1.0), std::invalid_argument);
}

TEST_CASE("piv interframe: the trapezoidal average of the frames, valid where valid in all",
          "[postproc][piv]") {
  std::vector<PivField> fields;
  std::vector<io::Frame> frames;
  for (int f = 0; f < 6; ++f) {
    frames.push_back(block_frame(f * kStep, f, 3 * kStep));
    fields.push_back(extract_piv_field(make_particle_view(frames.back(), "memory"),
                                       block_parameters(), block_plane(), f * kStep));
  }
  // Frames 0, 1, 2 (DT = 0.02): weights 1/4, 1/2, 1/4.
  const PivField average = average_piv_fields({&fields[0], &fields[1], &fields[2]});
  const double expected = 0.25 * u_at(0.0) + 0.5 * u_at(0.01) + 0.25 * u_at(0.02);
  CHECK(average.time == 0.0);
  int checked = 0;
  for (std::uint32_t j = 2; j + 2 < average.rows; ++j)
    for (std::uint32_t i = 2; i + 2 < average.columns; ++i) {
      const std::size_t w = average.index(i, j);
      REQUIRE(average.valid[w]);
      CHECK(average.u[w] == Approx(expected).epsilon(1e-5));
      CHECK(average.u[w] != Approx(u_at(0.0)).epsilon(1e-3));  // not the first frame alone
      CHECK(average.v[w] == Approx(-0.1).epsilon(1e-5));
      CHECK(std::abs(average.vorticity[w]) < 1e-6);
      ++checked;
    }
  CHECK(checked > 20);

  // Frames 2, 3, 4: frame 3 is dry beyond x = 0.2, so those windows are invalid in the
  // average although frames 2 and 4 have water there; windows at x < 0.15 stay valid.
  const PivField with_gap = average_piv_fields({&fields[2], &fields[3], &fields[4]});
  int invalid = 0, valid = 0;
  for (std::uint32_t j = 2; j + 2 < with_gap.rows; ++j)
    for (std::uint32_t i = 0; i < with_gap.columns; ++i) {
      const std::size_t w = with_gap.index(i, j);
      const double x = with_gap.x[w];
      if (x > 0.25) {
        CHECK(fields[2].valid[w]);
        CHECK(fields[4].valid[w]);
        CHECK_FALSE(with_gap.valid[w]);
        CHECK(with_gap.u[w] == 0.0);
        ++invalid;
      } else if (x > 0.05 && x < 0.15) {
        CHECK(with_gap.valid[w]);
        ++valid;
      }
    }
  CHECK(invalid > 0);
  CHECK(valid > 0);
}

TEST_CASE("piv interframe: the command averages and leaves out the run's last frames",
          "[postproc][piv]") {
  const std::string root = scratch_directory("piv_interframe");
  for (int f = 0; f < 6; ++f) write_output_frame(root, block_frame(f * kStep, f, -1.0));
  std::filesystem::create_directories(root + "/case");
  io::write_case_parameters(root + "/case/parameters.txt", block_parameters());
  const std::vector<std::string> plane = {
      root,   "--origin",  "0",       "0",           "0",   "--axis1", "0.3",
      "0",    "0",         "--axis2", "0",           "0",   "0.3",     "--window",
      "0.04", "--spacing", "0.02",    "--thickness", "0.02"};
  std::vector<std::string> arguments = plane;
  for (const char* extra : {"--interframe-time", "0.02", "--out"}) arguments.push_back(extra);
  arguments.push_back(root + "/averaged");
  REQUIRE(run_piv_command(arguments) == 0);
  const std::vector<PvdEntry> entries = read_pvd(root + "/averaged/piv.pvd");
  REQUIRE(entries.size() == 4);  // frames 4 and 5: no frame at t + 0.02 s
  CHECK(entries[3].time == Approx(0.03).margin(1e-12));
  const PivVectors vectors = read_piv_vectors(root + "/averaged/piv_000001.txt");
  const double expected = 0.25 * u_at(0.01) + 0.5 * u_at(0.02) + 0.25 * u_at(0.03);
  int checked = 0;
  for (std::size_t k = 0; k < vectors.x.size(); ++k) {
    if (vectors.x[k] < 0.06 || vectors.x[k] > 0.24 || vectors.y[k] < 0.06 || vectors.y[k] > 0.24)
      continue;
    CHECK(vectors.u[k] == Approx(expected).epsilon(1e-5));
    ++checked;
  }
  CHECK(checked > 20);
  arguments = plane;
  for (const char* extra : {"--interframe-time", "0"}) arguments.push_back(extra);
  CHECK_THROWS_AS(run_piv_command(arguments), std::invalid_argument);
  std::filesystem::remove_all(root);
}
