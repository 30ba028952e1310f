// Helpers of the GPU tests: skip without a GPU, load the shipped cases, run a backend for a number
// of steps, compare two final states particle by particle (matched by id).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solver/backend/backend.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/io/case_directory.hpp"

namespace scree::gpu_testing {

// True (after printing "skipped: no GPU" to stdout) when no CUDA device is usable.
bool skip_without_gpu(const std::string& test_name);

// A shipped case (cases/<name>/case.xml) at `dp` (0: the file's dp). Built in memory with the
// gencase library when this build has it; otherwise read from $SCREE_GPU_CASES/<name>, a case
// directory made beforehand by scree-gencase (bench/gpu/run.sh does this on the device).
io::CaseData load_shipped_case(const std::string& name, double dp);

struct RunRecord {
  std::vector<double> time_steps;
  std::vector<std::uint32_t> lost_ids;  // in report order, all steps
  std::vector<std::uint64_t> lost_steps;
  bool non_finite = false;
  std::uint32_t non_finite_id = 0;
  std::uint64_t non_finite_step = 0;
  std::string non_finite_what;
  ParticleState final_state;
};

// Loads `initial` into the backend and takes `steps` steps as the time loop does (t += dt),
// stopping after a non-finite report.
RunRecord run_steps(Backend& backend, const ParticleState& initial, int steps);

struct StateDifference {
  std::size_t compared = 0;
  std::size_t missing = 0;        // ids in one state only
  double maximum_position = 0.0;  // max |x_cpu - x_gpu| (m)
  double maximum_density = 0.0;   // max |rho_cpu - rho_gpu| / rho_cpu
  double maximum_velocity = 0.0;  // max |v_cpu - v_gpu| (m/s)
};

StateDifference compare_states(const ParticleState& reference, const ParticleState& other);

}  // namespace scree::gpu_testing
