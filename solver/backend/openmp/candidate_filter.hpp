// The CPU backend's interaction pass for one particle: the shared walk and the shared pair terms
// (fluid_pair_terms, solver/physics/sph/fluid_rates.hpp, the function the GPU's
// compute_fluid_rates calls for every pair), with two CPU-side steps around them. The walk
// visits all particles of the (2k+1)^3 cells around a particle (cells of h, support 2h: 125
// cells, ~1000 candidates for ~270 neighbours in the bulk); testing each candidate in scalar
// double precision was most of the pass.
//  1. Filter: each run of candidates is tested 8 at a time (AVX2) in single precision, and the
//     candidates that pair with a (inside the support, not a itself, not solid-solid) are
//     left-packed with their r_ab, in the walk's order.
//  2. Pair loop: the kept neighbours' fields are gathered (one 32-byte record each, an 8 x 8
//     transpose) and fluid_pair_terms is evaluated for 8 pairs at once (the compiler vectorises
//     the loop: add_kept_pairs). Per particle the additions run in a fixed order (lane l of each
//     group of 8, then lanes 0..7), so results do not depend on threads or schedule.
// The sums differ from compute_fluid_rates's by round-off only: the order of the additions, and
// r_ab taken from the cell-relative float copy below instead of double positions.
//
// The float positions are relative to the origin of the cell each particle was sorted into, so
// their precision follows the cell size, not the domain's extent (plain float coordinates would
// lose the distance to round-off in a large domain):
//   r_ab = (r_a - shift - O(first)) - ((i_b - i_first) * cell_size_x e_x + l_b),
// with O(c) the origin of cell c, l_b = r_b - O(cell of b) and i the cell's x index; every
// candidate of a run shares the run's y and z cell, so only x needs the cell index.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/neighbors/cell_grid.hpp"
#include "solver/physics/sph/fluid_rates.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

// Float positions relative to each particle's cell, structure of arrays, with the cell's x index
// and a fluid mask; and each particle's neighbour fields packed in one 32-byte record (one load
// per kept neighbour). Refreshed before every interaction pass (positions, velocities and
// densities change between the sort and the half-step pass). Arrays carry kPadding readable
// entries past the last particle for the 8-wide loads.
class CellLocalPositions {
 public:
  static constexpr std::size_t kPadding = 8;

  struct alignas(32) NeighbourRecord {
    float velocity_x, velocity_y, velocity_z;
    float density;
    float pressure_term;  // P / rho^2
    std::uint32_t kind;
    float unused[2];
  };

  // The origin of cell `cell`: the one expression both the copy and the filter use.
  static Vector3d cell_origin(const CellGrid& grid, const CellCoordinates& cell) {
    return {grid.origin.x + cell.x * grid.cell_size.x, grid.origin.y + cell.y * grid.cell_size.y,
            grid.origin.z + cell.z * grid.cell_size.z};
  }

  // `sorted_cell[i]`: the linear index of the cell particle i was sorted into.
  void refresh(const std::vector<Vector3d>& positions, const std::vector<Vector3f>& velocities,
               const std::vector<float>& densities, const std::vector<float>& pressure_terms,
               const std::vector<std::uint32_t>& kinds,
               const std::vector<std::uint32_t>& sorted_cell, const CellGrid& grid);

  const float* x() const { return x_.data(); }
  const float* y() const { return y_.data(); }
  const float* z() const { return z_.data(); }
  const std::int32_t* cell_x() const { return cell_x_.data(); }
  const std::int32_t* fluid() const {  // -1 fluid, 0 solid
    return fluid_.data();
  }
  const NeighbourRecord* records() const { return records_.data(); }

 private:
  std::vector<float> x_, y_, z_;
  std::vector<std::int32_t> cell_x_;
  std::vector<std::int32_t> fluid_;
  std::vector<NeighbourRecord> records_;
};

// The candidates that pair with particle a, in the walk's order, with their r_ab in single
// precision. Filled run by run (kCandidateChunk candidates at a time) and emptied into the sums
// when full and at the end, so the pair loop runs over all of a's neighbours at once.
constexpr std::uint32_t kCandidateChunk = 64;
constexpr std::uint32_t kKeptCapacity = 512 + kCandidateChunk + 8;
struct KeptCandidates {
  std::uint32_t count = 0;
  alignas(32) std::uint32_t index[kKeptCapacity];
  alignas(32) float r_x[kKeptCapacity];
  alignas(32) float r_y[kKeptCapacity];
  alignas(32) float r_z[kKeptCapacity];
  alignas(32) float distance_squared[kKeptCapacity];
  // The neighbours' fields, copied next to each other for the pair loop (add_kept_pairs).
  alignas(32) float velocity_x[kKeptCapacity];
  alignas(32) float velocity_y[kKeptCapacity];
  alignas(32) float velocity_z[kKeptCapacity];
  alignas(32) float density[kKeptCapacity];
  alignas(32) float pressure_term[kKeptCapacity];
  alignas(32) std::uint32_t kind[kKeptCapacity];
};

// Appends to `kept` the candidates [chunk_begin, chunk_end) (at most kCandidateChunk) of one
// run that pair with particle a: b != a, 1e-18 <= |r_ab|^2 < support_squared and, when a is a
// solid, b fluid (solid-solid pairs have no SPH terms). `base` = r_a - shift - O(first
// cell of the run), `first_cell_x` that cell's x index.
void filter_candidates(const CellLocalPositions& local, std::uint32_t chunk_begin,
                       std::uint32_t chunk_end, const Vector3f& base, int first_cell_x,
                       float cell_size_x, float support_squared, std::uint32_t a, bool fluid_a,
                       KeptCandidates& kept);

// One run of the walk as the filter needs it: candidates [begin, end), `base` = r_a - shift -
// O(first cell of the run) and that cell's x index.
struct CandidateRun {
  std::uint32_t begin, end;
  Vector3f base;
  std::int32_t first_cell_x;
};
// (2k+1)^2 rows of at most 3 runs (periodic x), k <= 2 (CellDivisions 1 or 2).
constexpr int kMaxCandidateRuns = 75;
// Where filter_runs stopped: run index and next candidate in it.
struct RunCursor {
  int run;
  std::uint32_t next;
};

// Filters runs[cursor.run ..] from candidate cursor.next on into `kept`, kCandidateChunk
// candidates at a time, in order; returns true when all runs are done, false when `kept` has no
// room for another chunk (empty it and call again: the cursor tells where to go on).
bool filter_runs(const CellLocalPositions& local, const CandidateRun* runs, int run_count,
                 float cell_size_x, float support_squared, std::uint32_t a, bool fluid_a,
                 KeptCandidates& kept, RunCursor& cursor);

// Copies the neighbour fields of kept candidates 0 .. count - 1 (count a multiple of 8) from
// their records into kept's arrays: 8 record loads and a transpose per 8 candidates.
void gather_kept_neighbours(const CellLocalPositions& local, std::uint32_t count,
                            KeptCandidates& kept);

// The pair terms of the kept candidates, added to `sum`. The pairs are taken 8 at a time, pair
// l of each group summed into lane l (independent lanes: the compiler evaluates the 8 pairs with
// one vector instruction per operation), then the lanes are added in order 0..7. The terms are
// those of compute_fluid_rates; only the order of the additions differs, and it depends on the
// particle arrays alone (not on threads or schedule). The last group is padded with neighbours
// at twice the support, whose terms are exactly zero.
constexpr std::uint32_t kPairLanes = 8;
template <bool kShifting, bool kTensile, TaitExponent kExponent, class Kernel>
SCREE_FORCEINLINE void add_kept_pairs(KeptCandidates& kept, const CellLocalPositions& local,
                                      const FluidModel& model, const Kernel& kernel,
                                      FluidRatesSum<kShifting, kTensile, Kernel>& sum) {
  const FluidPairCentre centre = sum.centre;
  const std::uint32_t count = kept.count;
  if (count == 0) return;
  const std::uint32_t padded = (count + kPairLanes - 1) / kPairLanes * kPairLanes;
  for (std::uint32_t k = count; k < padded; ++k) kept.index[k] = kept.index[0];
  gather_kept_neighbours(local, padded, kept);
  const float outside = 2.0f * sqrtf(model.support_squared);  // q = 4: W = grad W = 0
  for (std::uint32_t k = count; k < padded; ++k) {
    kept.r_x[k] = outside;
    kept.r_y[k] = 0.0f;
    kept.r_z[k] = 0.0f;
    kept.distance_squared[k] = outside * outside;
    kept.velocity_x[k] = centre.velocity.x;  // v_ab = 0
    kept.velocity_y[k] = centre.velocity.y;
    kept.velocity_z[k] = centre.velocity.z;
    kept.density[k] = centre.density;
    kept.pressure_term[k] = 0.0f;
    kept.kind[k] = make_particle_kind(ParticleType::fluid);
  }
  // Local copies: loads from them cannot fault, so the compiler may make the loads under the
  // pair's conditions unconditional (needed to vectorise).
  const FluidModel local_model = model;
  const Kernel local_kernel = kernel;
  float acceleration_x[kPairLanes] = {}, acceleration_y[kPairLanes] = {},
        acceleration_z[kPairLanes] = {};
  float density_rate[kPairLanes] = {}, diffusion_rate[kPairLanes] = {},
        viscous_rate[kPairLanes] = {};
  float gradient_x[kPairLanes] = {}, gradient_y[kPairLanes] = {}, gradient_z[kPairLanes] = {};
  float divergence[kPairLanes] = {};
  int blocked[kPairLanes] = {};
  for (std::uint32_t group = 0; group < padded; group += kPairLanes) {
#pragma omp simd simdlen(8)
    for (std::uint32_t lane = 0; lane < kPairLanes; ++lane) {
      const std::uint32_t k = group + lane;
      const FluidPairTerms terms = fluid_pair_terms<kShifting, kTensile, kExponent>(
          centre,
          {{kept.r_x[k], kept.r_y[k], kept.r_z[k]},
           kept.distance_squared[k],
           {kept.velocity_x[k], kept.velocity_y[k], kept.velocity_z[k]},
           kept.density[k],
           kept.pressure_term[k],
           kept.kind[k]},
          local_model, local_kernel);
      acceleration_x[lane] += terms.acceleration.x;
      acceleration_y[lane] += terms.acceleration.y;
      acceleration_z[lane] += terms.acceleration.z;
      density_rate[lane] += terms.density_rate;
      diffusion_rate[lane] += terms.diffusion_rate;
      viscous_rate[lane] =
          terms.viscous_rate > viscous_rate[lane] ? terms.viscous_rate : viscous_rate[lane];
      if constexpr (kShifting) {
        gradient_x[lane] += terms.concentration_gradient.x;
        gradient_y[lane] += terms.concentration_gradient.y;
        gradient_z[lane] += terms.concentration_gradient.z;
        divergence[lane] += terms.position_divergence;
        blocked[lane] |= terms.blocks_shifting ? 1 : 0;
      }
    }
  }
  for (std::uint32_t lane = 0; lane < kPairLanes; ++lane) {
    FluidPairTerms total;
    total.acceleration = {acceleration_x[lane], acceleration_y[lane], acceleration_z[lane]};
    total.density_rate = density_rate[lane];
    total.diffusion_rate = diffusion_rate[lane];
    total.viscous_rate = viscous_rate[lane];
    total.concentration_gradient = {gradient_x[lane], gradient_y[lane], gradient_z[lane]};
    total.position_divergence = divergence[lane];
    total.blocks_shifting = blocked[lane] != 0;
    sum.add(total);
  }
}

// compute_fluid_rates of particle a with the pre-filter and the vectorised pair loop: the same
// walk and the same pair terms (fluid_pair_terms). kExponent = seven (gamma = 7, the usual case)
// lets the pair loop vectorise; `any` runs the same code, mostly scalar.
template <bool kShifting, bool kTensile, TaitExponent kExponent, class Kernel, class View>
ParticleRates compute_fluid_rates_filtered(std::uint32_t a, const View& particles,
                                           const CellNeighbourWalker& walker,
                                           const CellLocalPositions& local, const FluidModel& model,
                                           const Kernel& kernel) {
  FluidRatesSum<kShifting, kTensile, Kernel> sum(a, particles, model, kernel);
  const CellGrid& grid = walker.grid;
  const float cell_size_x = static_cast<float>(grid.cell_size.x);
  KeptCandidates kept;
  CandidateRun runs[kMaxCandidateRuns];
  int run_count = 0;
  walker.for_each_run(sum.position_a, [&](std::uint32_t begin, std::uint32_t end,
                                          const Vector3d& shift, const CellCoordinates& first) {
    if (begin == end || run_count == kMaxCandidateRuns) return;
    runs[run_count++] = {
        begin, end, to_float(sum.position_a - shift - CellLocalPositions::cell_origin(grid, first)),
        first.x};
  });
  RunCursor cursor{0, run_count > 0 ? runs[0].begin : 0u};
  const bool fluid_a = sum.centre.type == ParticleType::fluid;
  while (!filter_runs(local, runs, run_count, cell_size_x, model.support_squared, a, fluid_a, kept,
                      cursor)) {
    add_kept_pairs<kShifting, kTensile, kExponent>(kept, local, model, kernel, sum);
    kept.count = 0;
  }
  add_kept_pairs<kShifting, kTensile, kExponent>(kept, local, model, kernel, sum);
  return sum.finish(model);
}

}  // namespace scree
