#include "solver/app/run_summary.hpp"

#include <sys/resource.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "solver/io/json_text.hpp"

namespace scree {

using io::json_number;
using io::json_string;

std::string format_run_summary(const RunSummary& s) {
  std::ostringstream out;
  out << "{\n";
  out << "  \"status\": " << json_string(s.status) << ",\n";
  out << "  \"message\": " << json_string(s.message) << ",\n";
  out << "  \"case\": " << json_string(s.case_directory) << ",\n";
  out << "  \"backend\": " << json_string(s.backend) << ",\n";
  out << "  \"ranks\": " << s.ranks << ",\n";
  out << "  \"particles_initial\": " << s.particles_initial << ",\n";
  out << "  \"particles_final\": " << s.particles_final << ",\n";
  out << "  \"particles_lost\": " << s.particles_lost << ",\n";
  out << "  \"steps\": " << s.steps << ",\n";
  out << "  \"steps_this_run\": " << s.steps_this_run << ",\n";
  out << "  \"simulated_time\": " << json_number(s.simulated_time) << ",\n";
  out << "  \"dt\": {\"min\": " << json_number(s.dt_min) << ", \"mean\": " << json_number(s.dt_mean)
      << ", \"max\": " << json_number(s.dt_max) << ", \"steps_at_dt_min\": " << s.steps_at_dt_min
      << "},\n";
  // Mean over the steps of all runs of this output folder (the totals survive a restart).
  const double substeps_mean =
      s.steps > 0 ? static_cast<double>(s.dem_substeps_total) / static_cast<double>(s.steps) : 0.0;
  out << "  \"dem_substeps\": {\"total\": " << s.dem_substeps_total
      << ", \"mean\": " << json_number(substeps_mean) << ", \"max\": " << s.dem_substeps_max
      << "},\n";
  out << "  \"wall_seconds\": " << json_number(s.wall_seconds) << ",\n";
  out << "  \"loop_seconds\": " << json_number(s.loop_seconds) << ",\n";
  out << "  \"cpu_seconds\": " << json_number(s.cpu_seconds) << ",\n";
  out << "  \"particle_steps_per_second\": " << json_number(s.particle_steps_per_second) << ",\n";
  out << "  \"bytes_per_particle\": " << json_number(s.bytes_per_particle) << ",\n";
  out << "  \"peak_resident_bytes\": " << s.peak_resident_bytes << ",\n";
  out << "  \"frames_written\": " << s.frames_written << ",\n";
  out << "  \"restarted_from_frame\": " << s.restarted_from_frame << "\n";
  out << "}\n";
  return out.str();
}

std::uint64_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports KiB
}

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace scree
