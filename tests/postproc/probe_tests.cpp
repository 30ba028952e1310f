// scree-postproc probe: pressure and water level on a known hydrostatic field, probe files,
// reference records and the error metrics.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "postproc/kernel_sampler.hpp"
#include "postproc/probe_comparison.hpp"
#include "postproc/probe_sampling.hpp"
#include "postproc/probe_series.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/case_directory.hpp"
#include "solver/physics/particle_kind.hpp"
#include "tests/postproc/test_frames.hpp"

using namespace scree;
using namespace scree::postproc;
using namespace scree::postproc::testing;

namespace {

constexpr double kDp = 0.01;
constexpr double kDepth = 0.2;  // water surface at z = 0.2
constexpr double kGravity = 9.81;
constexpr double kDensity = 1000.0;

io::CaseParameters hydrostatic_parameters() {
  io::CaseParameters parameters;
  parameters.dimensions = 3;
  parameters.dp = kDp;
  parameters.hdp = 2.0;
  parameters.smoothing_length = 2.0 * kDp;
  parameters.reference_density = kDensity;
  parameters.fluid_particle_mass = kDensity * kDp * kDp * kDp;
  parameters.boundary_particle_mass = parameters.fluid_particle_mass;
  parameters.domain_min = {-0.2, -0.2, -0.2};
  parameters.domain_max = {0.5, 0.5, 0.5};
  parameters.fluid_height = kDepth;
  parameters.speed_of_sound = 20.0 * std::sqrt(kGravity * kDepth);
  parameters.eos_b = parameters.speed_of_sound * parameters.speed_of_sound * kDensity / 7.0;
  return parameters;
}

// Water x, y in [0, 0.3], z in [0, 0.2] on the lattice (i + 1/2) dp, with p = rho g (H - z);
// a floor of 3 boundary layers below z = 0 spanning x, y in [-0.1, 0.4] (so that a gauge at
// x = 0.37 stands on a dry floor).
std::vector<TestParticle> hydrostatic_particles() {
  std::vector<TestParticle> particles;
  std::uint32_t id = 0;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      for (int k = 0; k < 20; ++k) {
        TestParticle particle;
        particle.id = id++;
        particle.position = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        particle.pressure = float(kDensity * kGravity * (kDepth - particle.position[2]));
        particle.density = float(kDensity);
        particle.velocity = {0.5f, 0.0f, 0.0f};
        particles.push_back(particle);
      }
  for (int i = -10; i < 40; ++i)
    for (int j = -10; j < 40; ++j)
      for (int k = 1; k <= 3; ++k) {
        TestParticle particle;
        particle.id = id++;
        particle.position = {(i + 0.5) * kDp, (j + 0.5) * kDp, -(k - 0.5) * kDp};
        particle.kind = make_particle_kind(ParticleType::boundary);
        particles.push_back(particle);
      }
  return particles;
}

}  // namespace

TEST_CASE("probe: pressure on a hydrostatic field is rho g (H - z)", "[postproc][probe]") {
  const io::Frame frame = make_frame(hydrostatic_particles(), 0.0, 0);
  const ParticleView view = make_particle_view(frame, "memory");
  const KernelSampler sampler(view, hydrostatic_parameters());
  // Points at least 2h from the water's sides and surface, off the lattice.
  for (const std::array<double, 3>& point : {std::array<double, 3>{0.15, 0.15, 0.1},
                                             {0.123, 0.171, 0.0567},
                                             {0.2, 0.1, 0.15},
                                             {0.08, 0.22, 0.0412}}) {
    const FluidSample sample = sampler.sample_fluid(point);
    const double expected = kDensity * kGravity * (kDepth - point[2]);
    CHECK(sample.pressure == Approx(expected).epsilon(0.01));
    CHECK(sample.kernel_sum == Approx(1.0).epsilon(0.02));
    CHECK(sample.velocity[0] == Approx(0.5).epsilon(1e-6));
  }
  // On the floor (half the support in the wall): Shepard still gives the hydrostatic value.
  CHECK(sampler.sample_fluid({0.15, 0.15, 0.0}).pressure ==
        Approx(kDensity * kGravity * kDepth).epsilon(0.05));
  // Far from any fluid: no neighbours, 0.
  const FluidSample dry = sampler.sample_fluid({1.0, 1.0, 0.1});
  CHECK(dry.neighbours == 0);
  CHECK(dry.pressure == 0.0);
}

TEST_CASE("probe: gauges find the free surface, a dry floor and an overtopped line",
          "[postproc][probe]") {
  const io::Frame frame = make_frame(hydrostatic_particles(), 0.0, 0);
  const ParticleView view = make_particle_view(frame, "memory");
  const KernelSampler sampler(view, hydrostatic_parameters());
  for (const std::array<double, 2>& xy :
       {std::array<double, 2>{0.15, 0.15}, {0.1, 0.2}, {0.0712, 0.0833}}) {
    GaugeLine gauge{"H", xy[0], xy[1], 0.0, 0.5, 0.0};
    CHECK(gauge_level(sampler, gauge, kDp / 4) == Approx(kDepth).margin(0.25 * kDp));
  }
  GaugeLine dry{"dry", 0.37, 0.15, 0.0, 0.5, 0.0};
  CHECK(gauge_level(sampler, dry, kDp / 4) == 0.0);
  GaugeLine overtopped{"top", 0.15, 0.15, 0.0, 0.1, 0.0};
  CHECK(gauge_level(sampler, overtopped, kDp / 4) == Approx(0.1));
  // Water lifted 1.5 dp off the floor (the dynamic-boundary gap): the gauge still finds it.
  auto lifted = hydrostatic_particles();
  for (TestParticle& particle : lifted)
    if (particle.kind == 0) particle.position[2] += 1.5 * kDp;
  const io::Frame lifted_frame = make_frame(lifted, 0.0, 0);
  const ParticleView lifted_view = make_particle_view(lifted_frame, "memory");
  const KernelSampler lifted_sampler(lifted_view, hydrostatic_parameters());
  GaugeLine middle{"H", 0.15, 0.15, 0.0, 0.5, 0.0};
  double lowest = 1.0;  // the gap: the fraction dips below 0.5 just above the floor
  for (double z = 0.0; z < 2.0 * kDp; z += 0.1 * kDp)
    lowest = std::min(lowest, lifted_sampler.filled_fraction({0.15, 0.15, z}));
  CHECK(lowest < 0.5);
  CHECK(gauge_level(lifted_sampler, middle, kDp / 4) ==
        Approx(kDepth + 1.5 * kDp).margin(0.25 * kDp));
  // A gauge starting above the floor reports the height above its bottom.
  GaugeLine raised{"raised", 0.15, 0.15, 0.05, 0.5, kDp / 8};
  CHECK(gauge_level(sampler, raised, kDp / 4) == Approx(kDepth - 0.05).margin(0.25 * kDp));
}

TEST_CASE("probe: series over a run folder, CSV round trip, damaged frame skipped",
          "[postproc][probe]") {
  const std::string root = scratch_directory("probe_series");
  const std::string output = root + "/out";
  io::CaseData case_data;
  case_data.parameters = hydrostatic_parameters();
  const auto particles = hydrostatic_particles();
  for (int f = 0; f < 3; ++f) write_output_frame(output, make_frame(particles, 0.1 * f, f));
  damage_file(output + "/frames/frame_000001.bin");
  std::filesystem::create_directories(root + "/case");
  io::write_case_parameters(root + "/case/parameters.txt", case_data.parameters);

  const ProbeDefinitions definitions = parse_probe_definitions(
      "point P1 0.15 0.15 0.1  # mid-depth\n\ngauge H1 0.15 0.15 0 0.5\n", "test", root);
  const ProbeSeries series = compute_probe_series(
      output, io::read_case_parameters(root + "/case/parameters.txt"), definitions, 1);
  REQUIRE(series.time.size() == 2);
  REQUIRE(series.skipped.size() == 1);
  CHECK(series.skipped[0].find("frame_000001.bin") == 0);
  CHECK(series.time[1] == Approx(0.2));
  CHECK(series.values[1][0] == Approx(kDensity * kGravity * 0.1).epsilon(0.01));
  CHECK(series.values[1][1] == Approx(kDepth).margin(0.25 * kDp));

  write_probe_csv(root + "/probes.csv", series);
  const ProbeSeries read_back = read_probe_csv(root + "/probes.csv");
  CHECK(read_back.names == std::vector<std::string>{"P1", "H1"});
  REQUIRE(read_back.time.size() == 2);
  CHECK(read_back.values[1][0] == Approx(series.values[1][0]).epsilon(1e-8));
  std::filesystem::remove_all(root);
}

TEST_CASE("probe: probe files are checked line by line", "[postproc][probe]") {
  CHECK_THROWS_WITH(parse_probe_definitions("point P1 0 0\n", "f.txt", "."),
                    Catch::Contains("f.txt:1"));
  CHECK_THROWS_WITH(parse_probe_definitions("point P1 0 0 0\npoint P1 1 1 1\n", "f.txt", "."),
                    Catch::Contains("used twice"));
  CHECK_THROWS_WITH(parse_probe_definitions("gauge H1 0 0 1 0.5\n", "f.txt", "."),
                    Catch::Contains("above"));
  CHECK_THROWS_WITH(parse_probe_definitions("sensor P1 0 0 0\n", "f.txt", "."),
                    Catch::Contains("unknown entry 'sensor'"));
  CHECK_THROWS_WITH(parse_probe_definitions("point P1 0 0 x\n", "f.txt", "."),
                    Catch::Contains("not a number"));
  const ProbeDefinitions definitions =
      parse_probe_definitions("reference data/p.dat\npoint P 1 2 3\n", "f.txt", "/base");
  REQUIRE(definitions.references.size() == 1);
  CHECK(definitions.references[0] == "/base/data/p.dat");
}

TEST_CASE("probe: the shipped SPHERIC test 2 probe file has P1..P8 and H1..H4",
          "[postproc][probe]") {
  const ProbeDefinitions definitions =
      read_probe_definitions(SCREE_SOURCE_DIR "/cases/dambreak3d/probes/spheric2.txt");
  REQUIRE(definitions.points.size() == 8);
  REQUIRE(definitions.gauges.size() == 4);
  CHECK(definitions.points[0].name == "P1");
  CHECK(definitions.points[0].position == std::array<double, 3>{0.8245, 0.471, 0.021});
  CHECK(definitions.points[7].position == std::array<double, 3>{0.6835, 0.471, 0.161});
  CHECK(definitions.gauges[1].name == "H2");
  CHECK(definitions.gauges[1].x == 0.992);
  CHECK(definitions.gauges[3].x == 2.638);
  CHECK(definitions.references.size() == 2);
  // Where the shared reference data exist, the probe names match their columns.
  if (std::filesystem::exists(definitions.references[0])) {
    const ReferenceRecord pressure = read_reference_record(definitions.references[0]);
    const ReferenceRecord level = read_reference_record(definitions.references[1]);
    CHECK(pressure.column_index("P1") == 1);
    CHECK(pressure.column_index("P8") == 8);
    CHECK(level.column_index("H4") == 4);
    CHECK(pressure.time.size() > 7000);
  }
}

TEST_CASE("probe: impact time, peak and NMAE against a record", "[postproc][probe]") {
  const std::string root = scratch_directory("probe_compare");
  // Record: P rises linearly 0 -> 2000 Pa over 0..1 s then falls; H = 1 + t.
  std::string text = "# Time (s)\tP1 (Pa)\tH1 (m)\n";
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.01 * i;
    const double p = t <= 1.0 ? 2000.0 * t : 2000.0 * (2.0 - t);
    text += std::to_string(t) + "\t" + std::to_string(p) + "\t" + std::to_string(1.0 + t) + "\n";
  }
  io::write_file_atomically(root + "/record.dat", text);
  const ReferenceRecord record = read_reference_record(root + "/record.dat");
  CHECK(record.names == std::vector<std::string>{"Time", "P1", "H1"});
  CHECK(record.value_at(2, 0.505) == Approx(1.505));

  ProbeDefinitions definitions =
      parse_probe_definitions("point P1 0 0 0\ngauge H1 0 0 0 1\n", "t", ".");
  ProbeSeries series;
  series.names = {"P1", "H1"};
  // Simulated: the pressure arrives 0.1 s late with a 10 % higher peak; the level is 10 % high.
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.05 * i;
    const double shifted = t - 0.1;
    const double p = shifted < 0 ? 0 : shifted <= 1.0 ? 2200.0 * shifted : 2200.0 * (2.0 - shifted);
    series.time.push_back(t);
    series.values.push_back({std::max(0.0, p), 1.1 * (1.0 + t)});
  }
  const auto comparisons = compare_probes(series, definitions, {record}, 1000.0);
  REQUIRE(comparisons.size() == 2);
  CHECK_FALSE(comparisons[0].is_gauge);
  CHECK(comparisons[0].reference_impact_time == Approx(0.51).margin(1e-9));  // first above 1 kPa
  CHECK(comparisons[0].simulated_impact_time == Approx(0.60).margin(1e-9));  // 2200 (t-0.1) > 1000
  CHECK(comparisons[0].reference_peak == Approx(2000.0));
  CHECK(comparisons[0].reference_peak_time == Approx(1.0));
  CHECK(comparisons[0].simulated_peak == Approx(2200.0));
  CHECK(comparisons[0].simulated_peak_time == Approx(1.1));
  CHECK(comparisons[1].is_gauge);
  CHECK(comparisons[1].normalised_mean_absolute_error == Approx(0.1).epsilon(1e-6));
  CHECK(comparisons[1].compared_samples == 41);
  const std::string table = format_comparison_table(comparisons, 1000.0);
  CHECK(table.find("P1") != std::string::npos);
  CHECK(table.find("0.1000") != std::string::npos);
  std::filesystem::remove_all(root);
}
