#include "gpu_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <unordered_map>

#include "solver/app/state_frames.hpp"
#include "solver/backend/cuda/cuda_backend.hpp"

#if defined(SCREE_GPU_TESTS_WITH_GENCASE)
#include "gencase/case_builder.hpp"
#include "gencase/case_xml_reader.hpp"
#endif

namespace scree::gpu_testing {

bool skip_without_gpu(const std::string& test_name) {
  if (cuda_device_count() > 0) return false;
  std::cout << test_name << ": skipped: no GPU (cuda_device_count() == 0)" << std::endl;
  return true;
}

io::CaseData load_shipped_case(const std::string& name, double dp) {
#if defined(SCREE_GPU_TESTS_WITH_GENCASE)
  gencase::ReadOptions options;
  if (dp > 0) options.dp_override = dp;
  const std::string file = std::string(SCREE_SOURCE_DIR) + "/cases/" + name + "/case.xml";
  return gencase::build_case(gencase::read_case_xml(file, options)).data;
#else
  const char* folder = std::getenv("SCREE_GPU_CASES");
  if (!folder || !*folder) {
    throw std::runtime_error(
        "this build has no gencase (SCREE_SOLVER_ONLY): set SCREE_GPU_CASES to a folder holding "
        "case directories made by scree-gencase (bench/gpu/run.sh does this), e.g. "
        "scree-gencase cases/" +
        name + "/case.xml $SCREE_GPU_CASES/" + name);
  }
  io::CaseData data = io::read_case_directory(std::string(folder) + "/" + name);
  if (dp > 0 && std::abs(data.parameters.dp - dp) > 1e-12 * dp) {
    throw std::runtime_error("case directory " + std::string(folder) + "/" + name +
                             " has dp = " + std::to_string(data.parameters.dp) +
                             ", the test wants " + std::to_string(dp));
  }
  return data;
#endif
}

RunRecord run_steps(Backend& backend, const ParticleState& initial, int steps) {
  RunRecord record;
  backend.load(initial);
  double time = 0.0;
  for (int step = 0; step < steps; ++step) {
    const StepReport report = backend.step(time, static_cast<std::uint64_t>(step));
    time += report.time_step;
    record.time_steps.push_back(report.time_step);
    for (const LostParticle& lost : report.lost) {
      record.lost_ids.push_back(lost.id);
      record.lost_steps.push_back(static_cast<std::uint64_t>(step));
    }
    if (report.non_finite) {
      record.non_finite = true;
      record.non_finite_id = report.non_finite_id;
      record.non_finite_step = static_cast<std::uint64_t>(step);
      record.non_finite_what = report.non_finite_what;
      break;
    }
  }
  backend.store(record.final_state);
  return record;
}

StateDifference compare_states(const ParticleState& reference, const ParticleState& other) {
  StateDifference difference;
  std::unordered_map<std::uint32_t, std::size_t> index_of;
  index_of.reserve(other.size());
  for (std::size_t j = 0; j < other.size(); ++j) index_of[other.id[j]] = j;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const auto found = index_of.find(reference.id[i]);
    if (found == index_of.end()) {
      ++difference.missing;
      continue;
    }
    const std::size_t j = found->second;
    ++difference.compared;
    const Vector3d dx = reference.position[i] - other.position[j];
    const Vector3f dv = reference.velocity[i] - other.velocity[j];
    const double position = std::sqrt(dx.x * dx.x + dx.y * dx.y + dx.z * dx.z);
    const double velocity = std::sqrt(static_cast<double>(dot(dv, dv)));
    const double density = std::abs(static_cast<double>(reference.density[i]) - other.density[j]) /
                           std::abs(static_cast<double>(reference.density[i]));
    // NaN never passes: a NaN difference becomes infinity.
    difference.maximum_position =
        std::max(difference.maximum_position, std::isnan(position) ? INFINITY : position);
    difference.maximum_velocity =
        std::max(difference.maximum_velocity, std::isnan(velocity) ? INFINITY : velocity);
    difference.maximum_density =
        std::max(difference.maximum_density, std::isnan(density) ? INFINITY : density);
  }
  difference.missing += other.size() > difference.compared ? other.size() - difference.compared : 0;
  return difference;
}

}  // namespace scree::gpu_testing
