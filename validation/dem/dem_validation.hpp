// scree-validate-dem: DEM validation scenes built in memory (tests/bodies/dem_scene.hpp) and run
// on the CPU backend, each at three or more resolutions, compared with closed forms and
// published tables; one result record per (case, resolution) in the schema of
// validation/README.md ("Result records"), and the DEM stability map ("Stability maps").
#pragma once

#include <string>
#include <vector>

namespace scree::dem_validation {

struct Options {
  bool quick = false;  // the coarsest resolution only (and buoyancy left out, see dem_buoyancy)
  int threads = 1;
  std::vector<std::string> cases;  // the families to run (empty: all, and the stability map)
  int resolution = -1;             // only this resolution index (-1: all)
  std::string backend = "cpu";     // "gpu": the wet buoyancy scene on the CUDA backend
  // Buoyancy's cube sides in particles (empty: 4, 6, 8); finer sides need the GPU.
  std::vector<int> buoyancy_sides;
  bool runs_resolution(int index) const {
    return (resolution < 0 || index == resolution) && (!quick || index == 0);
  }
};

struct Metric {
  std::string name;
  double value = 0.0;
  double tolerance = 0.0;
  std::string comparison = "<=";  // value <= tolerance passes
  bool pass = false;
  std::string unit;
  std::string description;
};

// One record: a case at one resolution.
struct ResultRecord {
  std::string case_name;
  std::string title;
  std::string resolution;  // e.g. "R=5dp"
  int resolution_index = 0;
  double dp = 0.0;
  std::size_t particles = 0;
  unsigned long long steps = 0;
  double wall_seconds = 0.0;
  std::string status = "finished";
  std::string backend = "cpu";
  std::string reference;  // what the scene is compared with, and where that comes from
  std::string device;     // empty: this machine's CPU (device_description)
  std::vector<Metric> metrics;
  std::string headline;  // the name of the metric that is the headline error
  // The metric the exit status and the unit test hold to (empty: the headline); buoyancy's
  // headline is its draft error against the 3 %, known short, and its gate the 8 % guard.
  std::string gate;
  bool pass = false;  // every metric passes

  // Adds a metric `value <= tolerance`.
  Metric& add(const std::string& name, double value, double tolerance, const std::string& unit,
              const std::string& description);
  const Metric& headline_metric() const;
  const Metric& gate_metric() const;
  void finish();  // sets pass from the metrics
};

// One cell of a stability map.
struct StabilityRun {
  std::string material;
  double young_modulus = 0.0;
  double step_multiplier = 0.0;  // dt / contact time-step bound
  bool substeps = false;
  double bound = 0.0;      // the contact bound b of this impact, s
  double time_step = 0.0;  // the (fluid) step, s
  double substep = 0.0;    // the shortest contact step taken, s
  int substeps_taken = 0;  // the most DEM sub-steps in one step
  double restitution = 0.0;
  double restitution_requested = 0.0;
  double penetration_dp = 0.0;  // deepest overlap of the touching particles / dp
  bool stable = false;
  std::string reason;
  double simulated_time = 0.0;
  double wall_seconds = 0.0;
};

// The scene families (each returns one record per resolution, coarsest first).
std::vector<ResultRecord> run_restitution(const Options& options);
std::vector<ResultRecord> run_contact_time(const Options& options);
std::vector<ResultRecord> run_incline(const Options& options);
std::vector<ResultRecord> run_oblique(const Options& options);
std::vector<ResultRecord> run_buoyancy(const Options& options);
std::vector<StabilityRun> run_stability_map(const Options& options);

// This machine's CPU as validate.py names it: "<model name>, <N> cores".
std::string device_description();
// Today's date, UTC, as YYYY-MM-DD.
std::string today();

// Output: the record as JSON (validation/README.md), its file name
// "<case>__<resolution>__<backend>.json", the stability map as JSON, and the printed tables.
std::string record_json(const ResultRecord& record);
std::string record_file_name(const ResultRecord& record);
std::string stability_json(const std::vector<StabilityRun>& runs);
std::string record_table(const std::vector<ResultRecord>& records);
std::string stability_table(const std::vector<StabilityRun>& runs);

// Runs the families of `options` (and the stability map), printing each table, and writes
// DIR/results/<record file> and DIR/stability/dem.json when `output_directory` is not empty.
struct ValidationRun {
  std::vector<ResultRecord> records;
  std::vector<StabilityRun> stability;
};
ValidationRun run_validation(const Options& options, const std::string& output_directory);

// Wall-clock seconds since an arbitrary origin.
double wall_clock();

}  // namespace scree::dem_validation
