// run.json: what a run did and how fast (docs/formats.md, "run.json").
#pragma once

#include <cstdint>
#include <string>

namespace scree {

struct RunSummary {
  std::string status;
  std::string message;
  std::string case_directory;
  std::string backend;
  int ranks = 1;  // MPI ranks of the run (docs/distributed.md)
  std::uint64_t particles_initial = 0;
  std::uint64_t particles_final = 0;
  std::uint64_t particles_lost = 0;
  std::uint64_t steps = 0;
  std::uint64_t steps_this_run = 0;
  double simulated_time = 0.0;
  double dt_min = 0.0;
  double dt_mean = 0.0;
  double dt_max = 0.0;
  std::uint64_t steps_at_dt_min = 0;
  std::uint64_t dem_substeps_total = 0;  // DEM sub-steps of all steps (0: no moving bodies)
  std::uint64_t dem_substeps_max = 0;    // the most in one step
  double wall_seconds = 0.0;
  double loop_seconds = 0.0;
  double cpu_seconds = 0.0;  // user + system time of the process (all threads)
  double particle_steps_per_second = 0.0;
  double bytes_per_particle = 0.0;
  std::uint64_t peak_resident_bytes = 0;
  std::uint64_t frames_written = 0;
  std::int64_t restarted_from_frame = -1;
};

std::string format_run_summary(const RunSummary& summary);
std::uint64_t peak_resident_bytes();
double process_cpu_seconds();

}  // namespace scree
