// Main of the GPU validation test: the validation tests of tests/validation, unchanged, with the
// solver on the GPU (gpu_validation_paths.hpp). Without a GPU it prints "skipped: no GPU" and
// succeeds.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdlib>
#include <iostream>
#include <string>

#include "gpu_validation_paths.hpp"
#include "solver/backend/cuda/cuda_backend.hpp"

namespace scree::gpu_testing {

namespace {

std::string from_environment(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

}  // namespace

const char* validation_source_directory() {
  static const std::string directory = from_environment("SCREE_SOURCE_DIR", SCREE_BUILD_SOURCE_DIR);
  return directory.c_str();
}

const char* validation_gencase_command() {
  static const std::string command = from_environment("SCREE_GENCASE", SCREE_BUILD_GENCASE);
  return command.c_str();
}

// SCREE_VALIDATION_BACKEND=cpu runs the same harness on the CPU backend, for comparison.
std::string validation_backend() {
  return from_environment("SCREE_VALIDATION_BACKEND", "gpu");
}

const char* validation_solver_command() {
  static const std::string command =
      from_environment("SCREE_SOLVER", SCREE_BUILD_SOLVER) + " --backend " + validation_backend();
  return command.c_str();
}

}  // namespace scree::gpu_testing

int main(int argc, char** argv) {
  if (scree::gpu_testing::validation_backend() == "gpu" && scree::cuda_device_count() == 0) {
    std::cout << "GPU validation (dambreak2d, hydrostatic2d): skipped: no GPU "
                 "(cuda_device_count() == 0)"
              << std::endl;
    return 0;
  }
  return Catch::Session().run(argc, argv);
}
