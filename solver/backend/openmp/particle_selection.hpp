// Which particles a loop of the CPU backend visits: all of them, or a list of indices (in
// ascending order, so that the cell-sorted layout stays in cache order). On several ranks
// (docs/distributed.md) a step visits only the particles whose results are kept: the second
// pass and the update skip the halo, whose copies are replaced at the next exchange, and the
// second pass may visit the part in two groups, those near a cut first, so that the exchange
// travels while the rest is computed.
#pragma once

#include <cstdint>
#include <vector>

namespace scree {

struct ParticleSelection {
  const std::uint32_t* indices = nullptr;  // nullptr: first, first + 1, ...
  std::int64_t first = 0;
  std::int64_t count = 0;

  static ParticleSelection all(std::int64_t count) { return {nullptr, 0, count}; }
  static ParticleSelection listed(const std::vector<std::uint32_t>& indices) {
    return {indices.data(), 0, static_cast<std::int64_t>(indices.size())};
  }
  // The k-th particle visited.
  std::int64_t operator[](std::int64_t k) const {
    return indices ? static_cast<std::int64_t>(indices[first + k]) : first + k;
  }
  // Visits k in [begin, end) of this selection.
  ParticleSelection slice(std::int64_t begin, std::int64_t end) const {
    return {indices, first + begin, end - begin};
  }
};

}  // namespace scree
