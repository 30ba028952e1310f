#include "gencase/lattice_shell.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "gencase/lattice.hpp"

namespace scree::gencase {

namespace {

// The lattice offsets within `layers` spacings, nearest first (most points outside a shell are
// found by the first few probes).
std::vector<std::array<std::int64_t, 3>> offsets_within(int layers, int dimensions) {
  std::vector<std::array<std::int64_t, 3>> offsets;
  const std::int64_t reach = layers;
  const std::int64_t y_reach = dimensions == 2 ? 0 : reach;
  for (std::int64_t i = -reach; i <= reach; ++i)
    for (std::int64_t j = -y_reach; j <= y_reach; ++j)
      for (std::int64_t k = -reach; k <= reach; ++k) {
        const std::int64_t squared = i * i + j * j + k * k;
        if (squared == 0 || squared > reach * reach) continue;
        offsets.push_back({i, j, k});
      }
  std::stable_sort(offsets.begin(), offsets.end(), [](const auto& a, const auto& b) {
    return a[0] * a[0] + a[1] * a[1] + a[2] * a[2] < b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
  });
  return offsets;
}

}  // namespace

std::vector<std::uint64_t> lattice_shell(const std::vector<std::uint64_t>& keys, int layers,
                                         int dimensions) {
  const std::vector<std::array<std::int64_t, 3>> offsets = offsets_within(layers, dimensions);
  std::vector<std::uint64_t> shell;
  for (const std::uint64_t key : keys) {
    const LatticeIndex index = unpack_lattice_key(key);
    for (const auto& offset : offsets) {
      const LatticeIndex neighbour = {index[0] + offset[0], index[1] + offset[1],
                                      index[2] + offset[2]};
      bool inside = true;
      for (int axis = 0; axis < 3 && inside; ++axis) inside = index_fits_key(neighbour[axis]);
      if (!inside || !std::binary_search(keys.begin(), keys.end(), pack_lattice_key(neighbour))) {
        shell.push_back(key);
        break;
      }
    }
  }
  return shell;  // in the order of `keys`: sorted
}

}  // namespace scree::gencase
