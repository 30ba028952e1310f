// scree-validate-dem's scenes at their coarsest resolution (its --quick run, without writing
// files): every headline and metric within its tolerance (buoyancy, left out of --quick, is run
// by `scree-validate-dem` in full and by tests/bodies/buoyancy_tests.cpp, label slow); the record
// JSON carries the schema's keys; the stability map finds every sub-stepped impact stable and
// the un-sub-stepped ones stable at the bound and unstable well past it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "dem_validation.hpp"
#include "heave_analysis.hpp"

using namespace scree::dem_validation;

namespace {

void check_records(const std::vector<ResultRecord>& records, const char* name) {
  REQUIRE(records.size() == 1);
  std::printf("%s", record_table(records).c_str());
  for (const ResultRecord& record : records) {
    CHECK(record.case_name == name);
    CHECK(record.particles > 0);
    CHECK(record.wall_seconds > 0.0);
    const Metric& gate = record.gate_metric();
    INFO(record.case_name << " " << record.resolution << ": " << gate.name << " = " << gate.value
                          << " (tolerance " << gate.tolerance << ")");
    CHECK(gate.pass);
    CHECK(gate.value <= gate.tolerance);
    // Every metric of these families within its tolerance too (the sliding regime of the oblique
    // impact at 3 %, the creep, the elastic energy).
    for (const Metric& metric : record.metrics) {
      INFO(metric.name << " = " << metric.value << " (tolerance " << metric.tolerance << ")");
      CHECK(metric.pass);
    }
    CHECK(!record.reference.empty());
    const std::string json = record_json(record);
    CHECK(json.find("\"reference\": \"" + record.reference + "\"") != std::string::npos);
    CHECK(json.find("\"device\": \"" + device_description() + "\"") != std::string::npos);
    CHECK(json.find("\"date\": \"" + today() + "\"") != std::string::npos);
    const std::string file = record_file_name(record);
    CHECK(file.rfind(std::string(name) + "__", 0) == 0);
    CHECK(file.size() > 10);
    CHECK(file.compare(file.size() - 10, 10, "__cpu.json") == 0);
    for (const char* key :
         {"\"case\"", "\"backend\": \"cpu\"", "\"resolution\"", "\"resolution_index\"", "\"dp\"",
          "\"particles\"", "\"steps\"", "\"wall_seconds\"", "\"status\"", "\"metrics\"",
          "\"error\"", "\"pass\""})
      CHECK(json.find(key) != std::string::npos);
  }
}

Options quick() {
  Options options;
  options.quick = true;
  return options;
}

}  // namespace

TEST_CASE("dem_restitution --quick: e within 2 % at 0.1-5 m/s", "[dem][validation]") {
  check_records(run_restitution(quick()), "dem_restitution");
}

TEST_CASE("dem_contact_time --quick: Hertz contact time within 2 %", "[dem][validation]") {
  check_records(run_contact_time(quick()), "dem_contact_time");
}

TEST_CASE("dem_incline --quick: g (sin - mu cos) within 1 %, no creep", "[dem][validation]") {
  check_records(run_incline(quick()), "dem_incline");
}

TEST_CASE("dem_oblique --quick: Chung & Ooi test 4 spin and e_t within 10 %", "[dem][validation]") {
  check_records(run_oblique(quick()), "dem_oblique");
}

TEST_CASE("buoyancy is left out of --quick", "[dem][validation]") {
  CHECK(run_buoyancy(quick()).empty());
}

TEST_CASE("heave analysis: period and decay of a damped oscillation", "[dem][heave]") {
  // A linear oscillator released from rest at z_eq + A: z = z_eq + A exp(-zeta w t) (cos(w_d t) +
  // zeta w / w_d sin(w_d t)), turning at t = n pi / w_d, sampled every 0.5 ms to t = 2 s, with a
  // jitter of +-0.4 of the noise level (no turning points of its own) and, in a second pass, a
  // drift of its mean height of -1 mm/s (the period holds; the swings change by the drift).
  const double equilibrium = 0.05, offset = 0.006, noise = 0.001;
  for (const double drift : {0.0, -0.001}) {
    for (const double zeta : {0.05, 0.15, 0.25}) {
      const double frequency = 2.0 * M_PI / 0.6;  // undamped, rad/s
      const double damped = frequency * std::sqrt(1.0 - zeta * zeta);
      std::vector<HeaveSample> samples;
      for (int k = 0; k <= 4000; ++k) {
        const double t = 5e-4 * k;
        const double jitter = (k % 2 ? 0.4 : -0.4) * noise;
        const double oscillation =
            std::cos(damped * t) + zeta * frequency / damped * std::sin(damped * t);
        samples.push_back({t, equilibrium + offset * std::exp(-zeta * frequency * t) * oscillation +
                                  drift * t + jitter});
      }
      const Heave heave = analyse_heave(samples, noise);
      INFO("zeta " << zeta << ", drift " << drift << ": " << heave.turning_points
                   << " turning points, period " << heave.period << " s, swings "
                   << heave.first_swing << " -> " << heave.third_swing << " m");
      CHECK(heave.turning_points >= 4);
      CHECK(heave.period == Approx(2.0 * M_PI / damped).epsilon(drift == 0.0 ? 0.005 : 0.03));
      if (drift == 0.0) {
        // Swings A (1 + q) and A q^2 (1 + q), q = exp(-pi zeta / sqrt(1 - zeta^2)), each to
        // within the jitter (0.4 noise at either end).
        const double q = std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
        CHECK(heave.first_swing == Approx(offset * (1.0 + q)).margin(0.8 * noise));
        CHECK(heave.third_swing == Approx(offset * q * q * (1.0 + q)).margin(0.8 * noise));
        CHECK(damping_ratio_from_decay(q * q) == Approx(zeta).epsilon(1e-9));
      }
    }
  }
  // Jitter alone: no turning point, no period.
  std::vector<HeaveSample> still;
  for (int k = 0; k < 1000; ++k) still.push_back({1e-3 * k, equilibrium + (k % 2 ? 4e-4 : -4e-4)});
  const Heave none = analyse_heave(still, noise);
  CHECK(none.turning_points == 0);
  CHECK(std::isnan(none.period));
}

TEST_CASE("the DEM stability map: sub-stepping keeps every impact stable", "[dem][validation]") {
  const std::vector<StabilityRun> runs = run_stability_map(quick());
  std::printf("%s", stability_table(runs).c_str());
  REQUIRE(runs.size() == 6 * 7 * 2);
  bool some_failure = false;
  for (const StabilityRun& run : runs) {
    INFO(run.material << " at " << run.step_multiplier << " b, sub-steps "
                      << (run.substeps ? "on" : "off") << ": " << run.reason);
    if (run.substeps) {
      CHECK(run.stable);
      CHECK(run.restitution == Approx(run.restitution_requested).epsilon(0.02));
      CHECK(run.substep <= run.bound);  // the plan never steps past the bound
    } else if (run.step_multiplier <= 1.0) {
      CHECK(run.stable);
      CHECK(run.restitution == Approx(run.restitution_requested).epsilon(0.02));
    }
    some_failure |= !run.stable;
  }
  CHECK(some_failure);  // the map can fail: uncapped steps far past the bound do
  const std::string json = stability_json(runs);
  for (const char* key :
       {"\"map\": \"dem\"", "\"backend\": \"cpu\"", "\"device\"", "\"date\"", "\"axes\"",
        "\"runs\"", "\"stable\"", "\"reason\"", "\"simulated_time\"", "\"wall_seconds\""})
    CHECK(json.find(key) != std::string::npos);
}
