// The GPU's interaction passes with their candidates compacted per warp: the shared-memory
// columns of one block and the warp's walk over the rows (solver/backend/compacted_rates.hpp has
// the walk and why).
#pragma once

#include <cuda_runtime.h>

#include <cstdint>

#include "solver/backend/compacted_rates.hpp"
#include "solver/backend/cuda/device_particle_view.cuh"

namespace scree::cuda {

// Shared memory of one block of `kThreads` threads, and the column of thread `thread`.
template <int kThreads>
struct KeptPairStorage {
  std::uint32_t index[kKeptPairs * kThreads];
  std::uint8_t image[kKeptPairs * kThreads];

  __device__ __forceinline__ KeptPairColumn column(int thread) {
    return {index + thread, image + thread, kThreads};
  }
};

// The rates of particle a, as compute_fluid_rates<kShifting, kTensile>(a, ...). Every thread of
// the warp must call it (the warp votes after each row); `active` false for the threads past the
// last particle, which walk nothing (a is then any valid index, e.g. 0).
template <bool kShifting, bool kTensile, class Kernel>
__device__ __forceinline__ ParticleRates
compute_fluid_rates_compacted(std::uint32_t a, bool active, const DeviceParticleView& particles,
                              const CellNeighbourWalker& walker, const FluidModel& model,
                              const Kernel& kernel, KeptPairColumn kept) {
  CompactedRates<kShifting, kTensile, Kernel, DeviceParticleView> walk(a, active, particles, walker,
                                                                       model, kernel, kept);
  const int rows = walker.row_count();
  for (int row = 0; row < rows; ++row) {
    walk.filter_row(row);
    if (__any_sync(0xffffffffu, walk.over_flush_level()) || row == rows - 1) walk.evaluate_kept();
  }
  return walk.sum.finish(model);
}

}  // namespace scree::cuda
