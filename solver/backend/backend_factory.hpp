// Chooses a backend by name ("cpu" or "gpu"); the GPU one exists when built with CUDA.
#pragma once

#include <memory>
#include <string>

#include "solver/backend/backend.hpp"

namespace scree {

std::unique_ptr<Backend> make_backend(const std::string& name, const SolverSettings& settings);
bool gpu_backend_available();

}  // namespace scree
