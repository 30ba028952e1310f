// The candidate pre-filter's compiled parts (candidate_filter.hpp): the float copy, the 8-wide
// distance test and the gather of the kept neighbours' records. In the CPU backend's library, so
// that every caller gets the AVX2 build (-march=x86-64-v3, solver/CMakeLists.txt); without AVX2
// the same functions run scalar.
#include "solver/backend/openmp/candidate_filter.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "solver/physics/particle_kind.hpp"

namespace scree {

namespace {

// For each 8-bit lane mask, the numbers of its set lanes in ascending order, one byte each.
struct LanePackTable {
  std::uint64_t lanes[256];
};
constexpr LanePackTable make_lane_pack_table() {
  LanePackTable table{};
  for (unsigned mask = 0; mask < 256; ++mask) {
    std::uint64_t packed = 0;
    int count = 0;
    for (unsigned lane = 0; lane < 8; ++lane) {
      if (mask & (1u << lane)) packed |= static_cast<std::uint64_t>(lane) << (8 * count++);
    }
    table.lanes[mask] = packed;
  }
  return table;
}
constexpr LanePackTable kLanePackTable = make_lane_pack_table();

}  // namespace

void CellLocalPositions::refresh(const std::vector<Vector3d>& positions,
                                 const std::vector<Vector3f>& velocities,
                                 const std::vector<float>& densities,
                                 const std::vector<float>& pressure_terms,
                                 const std::vector<std::uint32_t>& kinds,
                                 const std::vector<std::uint32_t>& sorted_cell,
                                 const CellGrid& grid) {
  const std::size_t count = positions.size();
  x_.assign(count + kPadding, 0.0f);
  y_.assign(count + kPadding, 0.0f);
  z_.assign(count + kPadding, 0.0f);
  cell_x_.assign(count + kPadding, 0);
  fluid_.assign(count + kPadding, 0);
  records_.resize(count);
  const std::uint32_t row = static_cast<std::uint32_t>(grid.counts[0]);
  const std::uint32_t plane = row * static_cast<std::uint32_t>(grid.counts[1]);
  const std::int64_t n = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::uint32_t linear = sorted_cell[i];
    const CellCoordinates cell{static_cast<int>(linear % row),
                               static_cast<int>((linear % plane) / row),
                               static_cast<int>(linear / plane)};
    const Vector3d local = positions[i] - cell_origin(grid, cell);
    x_[i] = static_cast<float>(local.x);
    y_[i] = static_cast<float>(local.y);
    z_[i] = static_cast<float>(local.z);
    cell_x_[i] = cell.x;
    fluid_[i] = is_fluid(kinds[i]) ? -1 : 0;
    records_[i] = {velocities[i].x,   velocities[i].y, velocities[i].z, densities[i],
                   pressure_terms[i], kinds[i],        {0.0f, 0.0f}};
  }
}

// filter_candidates, inlined into both callers.
static SCREE_FORCEINLINE void filter_chunk(const CellLocalPositions& local,
                                           std::uint32_t chunk_begin, std::uint32_t chunk_end,
                                           const Vector3f& base, int first_cell_x,
                                           float cell_size_x, float support_squared,
                                           std::uint32_t a, bool fluid_a, KeptCandidates& kept) {
  const float* x = local.x();
  const float* y = local.y();
  const float* z = local.z();
  const std::int32_t* cell_x = local.cell_x();
  const std::int32_t* fluid = local.fluid();
  std::uint32_t count = kept.count;
#if defined(__AVX2__)
  const __m256 base_x = _mm256_set1_ps(base.x);
  const __m256 base_y = _mm256_set1_ps(base.y);
  const __m256 base_z = _mm256_set1_ps(base.z);
  const __m256 size_x = _mm256_set1_ps(cell_size_x);
  const __m256 limit = _mm256_set1_ps(support_squared);
  const __m256 self_limit = _mm256_set1_ps(1e-18f);
  const __m256i any_kind = _mm256_set1_epi32(fluid_a ? -1 : 0);
  const __m256i first = _mm256_set1_epi32(first_cell_x);
  const __m256i self = _mm256_set1_epi32(static_cast<int>(a));
  const __m256i last = _mm256_set1_epi32(static_cast<int>(chunk_end));
  __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(chunk_begin)),
                                   _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  for (std::uint32_t j = chunk_begin; j < chunk_end; j += 8) {
    const __m256 cell_offset = _mm256_cvtepi32_ps(
        _mm256_sub_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(cell_x + j)), first));
    const __m256 dx = _mm256_sub_ps(
        base_x, _mm256_add_ps(_mm256_mul_ps(cell_offset, size_x), _mm256_loadu_ps(x + j)));
    const __m256 dy = _mm256_sub_ps(base_y, _mm256_loadu_ps(y + j));
    const __m256 dz = _mm256_sub_ps(base_z, _mm256_loadu_ps(z + j));
    const __m256 distance_squared = _mm256_add_ps(
        _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
    const __m256i pairs_with_a =
        _mm256_or_si256(any_kind, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(fluid + j)));
    const __m256i in_chunk =
        _mm256_andnot_si256(_mm256_cmpeq_epi32(index, self),
                            _mm256_and_si256(_mm256_cmpgt_epi32(last, index), pairs_with_a));
    const __m256 inside =
        _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(distance_squared, limit, _CMP_LT_OQ),
                                    _mm256_cmp_ps(distance_squared, self_limit, _CMP_GE_OQ)),
                      _mm256_castsi256_ps(in_chunk));
    const unsigned mask = static_cast<unsigned>(_mm256_movemask_ps(inside));
    // Left-pack the kept lanes (the table lists the set bits' lane numbers).
    const __m256i order = _mm256_cvtepu8_epi32(
        _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&kLanePackTable.lanes[mask])));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(kept.index + count),
                        _mm256_permutevar8x32_epi32(index, order));
    _mm256_storeu_ps(kept.r_x + count, _mm256_permutevar8x32_ps(dx, order));
    _mm256_storeu_ps(kept.r_y + count, _mm256_permutevar8x32_ps(dy, order));
    _mm256_storeu_ps(kept.r_z + count, _mm256_permutevar8x32_ps(dz, order));
    _mm256_storeu_ps(kept.distance_squared + count,
                     _mm256_permutevar8x32_ps(distance_squared, order));
    count += static_cast<std::uint32_t>(__builtin_popcount(mask));
    index = _mm256_add_epi32(index, _mm256_set1_epi32(8));
  }
#else
  for (std::uint32_t j = chunk_begin; j < chunk_end; ++j) {
    const float dx = base.x - (static_cast<float>(cell_x[j] - first_cell_x) * cell_size_x + x[j]);
    const float dy = base.y - y[j];
    const float dz = base.z - z[j];
    const float distance_squared = dx * dx + dy * dy + dz * dz;
    kept.index[count] = j;
    kept.r_x[count] = dx;
    kept.r_y[count] = dy;
    kept.r_z[count] = dz;
    kept.distance_squared[count] = distance_squared;
    const bool pairs = j != a && (fluid_a || fluid[j] != 0) && distance_squared < support_squared &&
                       distance_squared >= 1e-18f;
    count += pairs ? 1u : 0u;
  }
#endif
  kept.count = count;
}

void filter_candidates(const CellLocalPositions& local, std::uint32_t chunk_begin,
                       std::uint32_t chunk_end, const Vector3f& base, int first_cell_x,
                       float cell_size_x, float support_squared, std::uint32_t a, bool fluid_a,
                       KeptCandidates& kept) {
  filter_chunk(local, chunk_begin, chunk_end, base, first_cell_x, cell_size_x, support_squared, a,
               fluid_a, kept);
}

bool filter_runs(const CellLocalPositions& local, const CandidateRun* runs, int run_count,
                 float cell_size_x, float support_squared, std::uint32_t a, bool fluid_a,
                 KeptCandidates& kept, RunCursor& cursor) {
  while (cursor.run < run_count) {
    const CandidateRun& run = runs[cursor.run];
    while (cursor.next < run.end) {
      if (kept.count + kCandidateChunk + 8 > kKeptCapacity) return false;
      const std::uint32_t chunk_end =
          run.end - cursor.next > kCandidateChunk ? cursor.next + kCandidateChunk : run.end;
      filter_chunk(local, cursor.next, chunk_end, run.base, run.first_cell_x, cell_size_x,
                   support_squared, a, fluid_a, kept);
      cursor.next = chunk_end;
    }
    ++cursor.run;
    if (cursor.run < run_count) cursor.next = runs[cursor.run].begin;
  }
  return true;
}

void gather_kept_neighbours(const CellLocalPositions& local, std::uint32_t count,
                            KeptCandidates& kept) {
  const CellLocalPositions::NeighbourRecord* records = local.records();
#if defined(__AVX2__)
  for (std::uint32_t k = 0; k < count; k += 8) {
    __m256 row[8];
    for (int lane = 0; lane < 8; ++lane)
      row[lane] = _mm256_load_ps(reinterpret_cast<const float*>(records + kept.index[k + lane]));
    // 8 x 8 transpose; columns 0-5 are the fields.
    const __m256 t0 = _mm256_unpacklo_ps(row[0], row[1]);
    const __m256 t1 = _mm256_unpackhi_ps(row[0], row[1]);
    const __m256 t2 = _mm256_unpacklo_ps(row[2], row[3]);
    const __m256 t3 = _mm256_unpackhi_ps(row[2], row[3]);
    const __m256 t4 = _mm256_unpacklo_ps(row[4], row[5]);
    const __m256 t5 = _mm256_unpackhi_ps(row[4], row[5]);
    const __m256 t6 = _mm256_unpacklo_ps(row[6], row[7]);
    const __m256 t7 = _mm256_unpackhi_ps(row[6], row[7]);
    const __m256 u0 = _mm256_shuffle_ps(t0, t2, 0x44);
    const __m256 u1 = _mm256_shuffle_ps(t0, t2, 0xee);
    const __m256 u2 = _mm256_shuffle_ps(t1, t3, 0x44);
    const __m256 u3 = _mm256_shuffle_ps(t1, t3, 0xee);
    const __m256 u4 = _mm256_shuffle_ps(t4, t6, 0x44);
    const __m256 u5 = _mm256_shuffle_ps(t4, t6, 0xee);
    const __m256 u6 = _mm256_shuffle_ps(t5, t7, 0x44);
    const __m256 u7 = _mm256_shuffle_ps(t5, t7, 0xee);
    _mm256_store_ps(kept.velocity_x + k, _mm256_permute2f128_ps(u0, u4, 0x20));
    _mm256_store_ps(kept.velocity_y + k, _mm256_permute2f128_ps(u1, u5, 0x20));
    _mm256_store_ps(kept.velocity_z + k, _mm256_permute2f128_ps(u2, u6, 0x20));
    _mm256_store_ps(kept.density + k, _mm256_permute2f128_ps(u3, u7, 0x20));
    _mm256_store_ps(kept.pressure_term + k, _mm256_permute2f128_ps(u0, u4, 0x31));
    _mm256_store_si256(reinterpret_cast<__m256i*>(kept.kind + k),
                       _mm256_castps_si256(_mm256_permute2f128_ps(u1, u5, 0x31)));
  }
#else
  for (std::uint32_t k = 0; k < count; ++k) {
    const CellLocalPositions::NeighbourRecord& record = records[kept.index[k]];
    kept.velocity_x[k] = record.velocity_x;
    kept.velocity_y[k] = record.velocity_y;
    kept.velocity_z[k] = record.velocity_z;
    kept.density[k] = record.density;
    kept.pressure_term[k] = record.pressure_term;
    kept.kind[k] = record.kind;
  }
#endif
}

}  // namespace scree
