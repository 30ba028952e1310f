// The CUDA backend: one CUDA thread per particle around the same HOSTDEVICE physics as the OpenMP
// backend (compute_fluid_rates, the symplectic/Verlet updates, check_particle). Plain C++ header:
// backend_factory.cpp and the tests include it without nvcc.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "solver/backend/backend.hpp"
#include "solver/backend/solver_settings.hpp"

namespace scree {

// Usable CUDA devices; 0 when there is no driver or no GPU (never throws).
int cuda_device_count();

// Thrown when the particles do not fit in the free GPU memory; the message says how many would.
class CudaOutOfMemoryError : public std::runtime_error {
 public:
  CudaOutOfMemoryError(const std::string& message, std::size_t particles_that_fit)
      : std::runtime_error(message), particles_that_fit_(particles_that_fit) {}
  std::size_t particles_that_fit() const { return particles_that_fit_; }

 private:
  std::size_t particles_that_fit_;
};

// Device memory that `particle_count` particles need with these settings, checked against the
// free memory of the current device (cudaMemGetInfo). Throws CudaOutOfMemoryError when short.
// The backend's load() runs exactly this check before it allocates anything.
struct CudaMemoryPlan {
  std::size_t particle_count = 0;
  std::size_t per_particle_bytes = 0;  // particle arrays, per particle
  std::size_t fixed_bytes = 0;         // cell table, sort scratch, counters
  std::size_t total_bytes = 0;
  std::size_t free_bytes = 0;  // free on the device when checked
};
// `extra_bytes_per_particle`: arrays beyond one rank's (the halo masks on several ranks).
CudaMemoryPlan plan_cuda_memory(std::size_t particle_count, const SolverSettings& settings,
                                std::size_t extra_bytes_per_particle = 0);

std::unique_ptr<Backend> make_cuda_backend(const SolverSettings& settings);

}  // namespace scree
