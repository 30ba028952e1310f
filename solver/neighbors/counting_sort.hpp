// Stable counting sort of particles by cell (host). A stable sort of the same input always gives
// the same order, which makes runs (and restarts) reproducible bit for bit.
#pragma once

#include <cstdint>
#include <vector>

namespace scree {

// `cell_of_particle[i]` in [0, cell_count] (cell_count marks a particle to drop). Fills
// `permutation` (new position j holds old particle permutation[j], dropped ones last) and
// `cell_begin` (cell_count + 1 entries; cell_begin[cell_count] is the number of kept particles).
void counting_sort_by_cell(const std::vector<std::uint32_t>& cell_of_particle,
                           std::uint32_t cell_count, std::vector<std::uint32_t>& permutation,
                           std::vector<std::uint32_t>& cell_begin);

}  // namespace scree
