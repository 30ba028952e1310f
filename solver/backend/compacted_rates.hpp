// compute_fluid_rates with its candidates compacted before the pair terms: the GPU's interaction
// passes (cuda/compacted_rates.cuh drives it, one warp of 32 threads at a time; the unit tests
// drive it on the host, lane by lane).
//
// The walk visits ~1000 candidates per particle for ~270 neighbours (cells of h, support 2h:
// 125 cells). Evaluated as they come (compute_fluid_rates, fluid_rates.hpp), a warp runs the pair
// terms, ~100 instructions, at every candidate where any one of its 32 threads has a neighbour:
// with ~27 % of the candidates inside the support, nearly all of them, most lanes idle.
// Here each thread first tests its candidates (FluidRatesSum's pairs_with_kind and
// inside_support on the r_ab of add_candidate, in the walk's order) and keeps the indices of
// those that pair in a column of shared memory; the warp then evaluates the kept pairs together
// (FluidRatesSum::add_pair), all lanes busy but for the differences in their counts. The rows of
// the walk (CellNeighbourWalker::for_each_run_in_row) are taken in step by the whole warp, which
// votes after each row whether any lane's column is more than half full; a lane whose column
// fills inside a row empties it alone (rare: a row holds ~11 neighbours on average and ~32 at
// most in a fluid at rest, h = 2 dp).
// The pairs are added in the walk's order with the same r_ab (recomputed from the same double
// expression; the run's periodic image is stored as a code of one byte), so the sums are those
// of compute_fluid_rates.
#pragma once

#include <cstdint>

#include "solver/neighbors/cell_grid.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/sph/fluid_rates.hpp"

namespace scree {

// Kept pairs per thread between two evaluations (on the GPU 5 B each in shared memory: 30 KB for
// a block of 128 threads, so that 7 blocks fit on an SM as the kernels' registers allow). A build
// may set SCREE_CUDA_KEPT_PAIRS (CMAKE_CUDA_FLAGS=-DSCREE_CUDA_KEPT_PAIRS=N) to measure another
// size.
#ifndef SCREE_CUDA_KEPT_PAIRS
#define SCREE_CUDA_KEPT_PAIRS 48
#endif
constexpr int kKeptPairs = SCREE_CUDA_KEPT_PAIRS;
constexpr int kKeptFlushLevel = kKeptPairs / 2;

// One thread's column of kept pairs (entry k at k * stride).
struct KeptPairColumn {
  std::uint32_t* index;
  std::uint8_t* image;  // the run's periodic image (encode_image, cell_grid.hpp)
  int stride;
};

// The walk of one particle a in rows: filter_row(row) for row = 0 .. row_count() - 1, with
// evaluate_kept() whenever the warp's vote on over_flush_level() says so and after the last row;
// then sum.finish(model) is compute_fluid_rates<kShifting, kTensile>(a, ...). An inactive walk
// (a thread past the last particle, a any valid index) filters nothing but joins the votes.
template <bool kShifting, bool kTensile, class Kernel, class View>
struct CompactedRates {
  FluidRatesSum<kShifting, kTensile, Kernel> sum;
  const View& particles;
  const CellNeighbourWalker& walker;
  const FluidModel& model;
  const Kernel& kernel;
  KeptPairColumn kept;
  bool active;
  bool periodic;
  CellCoordinates centre;
  int kept_count = 0;
  int lone_evaluations = 0;  // evaluations of a full column inside a row (tests count them)

  SCREE_HOSTDEVICE SCREE_FORCEINLINE CompactedRates(
      std::uint32_t a, bool is_active, const View& view, const CellNeighbourWalker& cell_walker,
      const FluidModel& fluid_model, const Kernel& smoothing_kernel, KeptPairColumn column)
      : sum(a, view, fluid_model, smoothing_kernel),
        particles(view),
        walker(cell_walker),
        model(fluid_model),
        kernel(smoothing_kernel),
        kept(column),
        active(is_active) {
    const CellGrid& grid = walker.grid;
    periodic = grid.periodic[0] || grid.periodic[1] || grid.periodic[2];
    centre = grid.cell_of(sum.position_a);
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE bool over_flush_level() const {
    return kept_count > kKeptFlushLevel;
  }

  // Keeps the candidates of row `row` that pair with a.
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void filter_row(int row) {
    if (!active) return;
    walker.for_each_run_in_row(
        sum.position_a, centre, row,
        [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift, const CellCoordinates&) {
          const Vector3d shifted_position_a = sum.position_a - shift;
          const std::uint8_t image = encode_image(shift);
          for (std::uint32_t b = begin; b < end; ++b) {
            if (!sum.pairs_with_kind(particles.kind(b))) continue;
            const Vector3f r_ab = to_float(shifted_position_a - particles.position(b));
            if (!sum.inside_support(squared_norm(r_ab), model)) continue;
            if (kept_count == kKeptPairs) {  // this lane alone: rare
              evaluate_kept();
              ++lone_evaluations;
            }
            kept.index[kept_count * kept.stride] = b;
            kept.image[kept_count * kept.stride] = image;
            ++kept_count;
          }
        });
  }

  // The kept pairs' terms, in the order they were kept.
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void evaluate_kept() {
    for (int k = 0; k < kept_count; ++k) {
      const std::uint32_t b = kept.index[k * kept.stride];
      const Vector3d shifted_position_a =
          periodic ? sum.position_a - decode_image(kept.image[k * kept.stride], walker.grid.period)
                   : sum.position_a;  // the same bits as position_a - {0, 0, 0}
      const Vector3f r_ab = to_float(shifted_position_a - particles.position(b));
      sum.add_pair(b, particles.kind(b), r_ab, squared_norm(r_ab), particles, model, kernel);
    }
    kept_count = 0;
  }
};

}  // namespace scree
