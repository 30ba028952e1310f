#include "solver/neighbors/counting_sort.hpp"

namespace scree {

void counting_sort_by_cell(const std::vector<std::uint32_t>& cell_of_particle,
                           std::uint32_t cell_count, std::vector<std::uint32_t>& permutation,
                           std::vector<std::uint32_t>& cell_begin) {
  const std::size_t count = cell_of_particle.size();
  // One extra bucket for dropped particles, one for the end sentinel.
  cell_begin.assign(static_cast<std::size_t>(cell_count) + 2, 0u);
  for (std::size_t i = 0; i < count; ++i) ++cell_begin[cell_of_particle[i] + 1];
  for (std::size_t c = 1; c < cell_begin.size(); ++c) cell_begin[c] += cell_begin[c - 1];
  permutation.resize(count);
  std::vector<std::uint32_t> cursor(cell_begin.begin(), cell_begin.end() - 1);
  for (std::size_t i = 0; i < count; ++i) {
    permutation[cursor[cell_of_particle[i]]++] = static_cast<std::uint32_t>(i);
  }
  cell_begin.resize(static_cast<std::size_t>(cell_count) + 1);  // drop the sentinel bucket
}

}  // namespace scree
