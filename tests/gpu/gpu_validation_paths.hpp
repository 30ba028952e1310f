// Force-included into the validation sources of tests/validation when they are built as the GPU
// validation test: their SCREE_SOURCE_DIR / SCREE_GENCASE_EXECUTABLE / SCREE_SOLVER_EXECUTABLE
// become these functions, so the very same validation code runs the solver with --backend gpu,
// from any folder (the device machines hold the repository at another path).
#pragma once

#include <string>

namespace scree::gpu_testing {

// $SCREE_SOURCE_DIR, else the source folder of this build.
const char* validation_source_directory();
// $SCREE_GENCASE, else the scree-gencase of this build (or scree-gencase on the PATH).
const char* validation_gencase_command();
// $SCREE_VALIDATION_BACKEND: gpu (default) or cpu.
std::string validation_backend();
// "$SCREE_SOLVER --backend <backend>", SCREE_SOLVER defaulting to the scree-solver of this build.
const char* validation_solver_command();

}  // namespace scree::gpu_testing
