// plan_cuda_memory (cuda_backend.hpp): what a particle count needs against the free memory.
#include <cuda_runtime.h>

#include <algorithm>
#include <limits>
#include <string>

#include "solver/backend/cuda/cuda_backend.hpp"
#include "solver/backend/cuda/cuda_memory.cuh"
#include "solver/backend/cuda/device_particle_view.cuh"

namespace scree {

using cuda::device_name;
using cuda::gibibytes;
using cuda::per_particle_bytes;
using cuda::sort_scratch_bytes;

CudaMemoryPlan plan_cuda_memory(std::size_t particle_count, const SolverSettings& settings,
                                std::size_t extra_bytes_per_particle) {
  CudaMemoryPlan plan;
  plan.particle_count = particle_count;
  plan.per_particle_bytes = per_particle_bytes(settings) + extra_bytes_per_particle;
  const std::uint32_t cell_count = settings.grid.cell_count();
  plan.fixed_bytes = (static_cast<std::size_t>(cell_count) + 1) * sizeof(std::uint32_t) +
                     sort_scratch_bytes(particle_count, cell_count) + sizeof(cuda::StepCounters) +
                     sizeof(std::uint32_t) + 4096;
  const double total = static_cast<double>(particle_count) * plan.per_particle_bytes +
                       static_cast<double>(plan.fixed_bytes);
  plan.total_bytes =
      total < 1e19 ? static_cast<std::size_t>(total) : std::numeric_limits<std::size_t>::max();
  std::size_t free_bytes = 0;
  std::size_t total_device_bytes = 0;
  SCREE_CUDA_CHECK(cudaMemGetInfo(&free_bytes, &total_device_bytes));
  plan.free_bytes = free_bytes;
  // Keep 2 % of the card (at least 256 MiB) for the driver, CUB's launches and fragmentation.
  const std::size_t reserve =
      std::max<std::size_t>(total_device_bytes / 50, std::size_t{256} << 20);
  const std::size_t usable = free_bytes > reserve ? free_bytes - reserve : 0;
  if (total > static_cast<double>(usable)) {
    // The count suggested leaves a further 1 % of the free memory: the driver takes some as the
    // kernels load (lazy module loading, about 70 MiB on an H100), so that the count still fits
    // when it is asked for.
    const std::size_t margin = free_bytes / 100;
    const std::size_t fit = usable > plan.fixed_bytes + margin
                                ? (usable - plan.fixed_bytes - margin) / plan.per_particle_bytes
                                : 0;
    throw CudaOutOfMemoryError(
        "GPU out of memory: " + std::to_string(particle_count) + " particles need " +
            gibibytes(plan.total_bytes) + " (" + std::to_string(plan.per_particle_bytes) +
            " bytes per particle + " + gibibytes(plan.fixed_bytes) +
            " for cells and sorting) but " + device_name() + " has " + gibibytes(free_bytes) +
            " free of " + gibibytes(total_device_bytes) + "; at most " + std::to_string(fit) +
            " particles fit: coarsen dp or run on the CPU backend",
        fit);
  }
  return plan;
}

}  // namespace scree
