// compute_fluid_rates for the GPU with its candidates compacted before the pair terms.
//
// The walk visits ~1000 candidates per particle for ~270 neighbours (cells of h, support 2h:
// 125 cells). Evaluated as they come (compute_fluid_rates, fluid_rates.hpp), a warp runs the pair
// terms, ~100 instructions, at every candidate where any one of its 32 threads has a neighbour:
// with ~27 % of the candidates inside the support, nearly all of them, most lanes idle.
// Here each thread first tests its candidates (kind, r_ab, |r_ab|^2: the tests of
// FluidRatesSum::add_candidate, in the same order) and keeps the indices of those that pair in
// a column of shared memory; the warp then evaluates the kept pairs together (FluidRatesSum::
// add_pair, the terms the CPU backend evaluates), all lanes busy but for the differences in
// their counts. The rows of the walk (CellNeighbourWalker::for_each_run_in_row) are taken in
// step by the whole warp, which votes after each row whether any lane's column is more than half
// full; a lane whose column fills inside a row empties it alone (rare: a row holds ~11
// neighbours on average and ~32 at most in a fluid at rest, h = 2 dp).
// The pairs are added in the walk's order with the same r_ab (recomputed from the same double
// expression, the run's periodic image stored as a 3-bit-per-axis code), so the sums are those
// of compute_fluid_rates.
#pragma once

#include <cuda_runtime.h>

#include <cstdint>

#include "solver/backend/cuda/device_particle_view.cuh"
#include "solver/neighbors/cell_grid.hpp"
#include "solver/physics/sph/fluid_rates.hpp"

namespace scree::cuda {

// Kept pairs per thread between two evaluations (shared memory: 5 B each, 30 KB for a block of
// 128 threads, so that 7 blocks fit on an SM as the kernels' registers allow). A build may set
// SCREE_CUDA_KEPT_PAIRS (CMAKE_CUDA_FLAGS=-DSCREE_CUDA_KEPT_PAIRS=N) to measure another size.
#ifndef SCREE_CUDA_KEPT_PAIRS
#define SCREE_CUDA_KEPT_PAIRS 48
#endif
constexpr int kKeptPairs = SCREE_CUDA_KEPT_PAIRS;
constexpr int kKeptFlushLevel = kKeptPairs / 2;

// A thread's column of the block's kept-pair arrays (entry k at k * stride).
struct KeptPairColumn {
  std::uint32_t* index;
  std::uint8_t* image;  // the run's periodic image: (sx + 1) + 3 (sy + 1) + 9 (sz + 1)
  int stride;
};

// Shared memory of one block of `kThreads` threads, and the column of thread `thread`.
template <int kThreads>
struct KeptPairStorage {
  std::uint32_t index[kKeptPairs * kThreads];
  std::uint8_t image[kKeptPairs * kThreads];

  __device__ __forceinline__ KeptPairColumn column(int thread) {
    return {index + thread, image + thread, kThreads};
  }
};

__device__ __forceinline__ int image_sign(double shift) {
  return shift > 0.0 ? 2 : (shift < 0.0 ? 0 : 1);
}

__device__ __forceinline__ std::uint8_t encode_image(const Vector3d& shift) {
  return static_cast<std::uint8_t>(image_sign(shift.x) + 3 * image_sign(shift.y) +
                                   9 * image_sign(shift.z));
}

// The walk's shift back from its code: (s - 1) * period is exactly -period, 0 or +period.
__device__ __forceinline__ Vector3d decode_image(std::uint8_t code, const Vector3d& period) {
  return {static_cast<double>(code % 3 - 1) * period.x,
          static_cast<double>(code / 3 % 3 - 1) * period.y,
          static_cast<double>(code / 9 - 1) * period.z};
}

// The rates of particle a, as compute_fluid_rates<kShifting, kTensile>(a, ...). Every thread of
// the warp must call it (the warp votes after each row); `active` false for the threads past the
// last particle, which walk nothing (a is then any valid index, e.g. 0).
template <bool kShifting, bool kTensile, class Kernel>
__device__ __forceinline__ ParticleRates
compute_fluid_rates_compacted(std::uint32_t a, bool active, const DeviceParticleView& particles,
                              const CellNeighbourWalker& walker, const FluidModel& model,
                              const Kernel& kernel, KeptPairColumn kept) {
  FluidRatesSum<kShifting, kTensile, Kernel> sum(a, particles, model, kernel);
  const CellGrid& grid = walker.grid;
  const bool periodic = grid.periodic[0] || grid.periodic[1] || grid.periodic[2];
  int kept_count = 0;
  // The kept pairs' terms, in the order they were kept.
  const auto evaluate_kept = [&]() {
    for (int k = 0; k < kept_count; ++k) {
      const std::uint32_t b = kept.index[k * kept.stride];
      const Vector3d shifted_position_a =
          periodic ? sum.position_a - decode_image(kept.image[k * kept.stride], grid.period)
                   : sum.position_a - Vector3d{0.0, 0.0, 0.0};
      const Vector3f r_ab = to_float(shifted_position_a - particles.position(b));
      sum.add_pair(b, particles.kind(b), r_ab, squared_norm(r_ab), particles, model, kernel);
    }
    kept_count = 0;
  };
  const CellCoordinates centre = grid.cell_of(sum.position_a);
  const int rows = walker.row_count();
  for (int row = 0; row < rows; ++row) {
    if (active) {
      walker.for_each_run_in_row(centre, row,
                                 [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift,
                                     const CellCoordinates&) {
                                   const Vector3d shifted_position_a = sum.position_a - shift;
                                   const std::uint8_t image = encode_image(shift);
                                   for (std::uint32_t b = begin; b < end; ++b) {
                                     if (!sum.pairs_with_kind(particles.kind(b))) continue;
                                     const Vector3f r_ab =
                                         to_float(shifted_position_a - particles.position(b));
                                     if (!sum.inside_support(squared_norm(r_ab), model)) continue;
                                     if (kept_count == kKeptPairs)
                                       evaluate_kept();  // this lane alone: rare
                                     kept.index[kept_count * kept.stride] = b;
                                     kept.image[kept_count * kept.stride] = image;
                                     ++kept_count;
                                   }
                                 });
    }
    if (__any_sync(0xffffffffu, kept_count > kKeptFlushLevel) || row == rows - 1) evaluate_kept();
  }
  return sum.finish(model);
}

}  // namespace scree::cuda
