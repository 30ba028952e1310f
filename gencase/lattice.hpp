// THE particle lattice of the whole project: particles sit at (i + 0.5) dp for integer i on
// each axis (origin 0,0,0), so fluid, walls and bodies interleave without gaps or overlaps.
// In 2D only x and z are used; every particle has lattice index 0 and coordinate exactly 0
// along y.
#pragma once

#include <array>
#include <cstdint>

namespace scree::gencase {

using LatticeIndex = std::array<std::int64_t, 3>;

// The coordinate of lattice index i: (i + 0.5) dp.
inline double lattice_coordinate(std::int64_t index, double dp) {
  return (static_cast<double>(index) + 0.5) * dp;
}

// An inclusive range [first, last] of lattice indices along one axis (empty when first > last).
struct IndexRange {
  std::int64_t first = 0;
  std::int64_t last = -1;

  bool empty() const { return first > last; }
  std::int64_t count() const { return empty() ? 0 : last - first + 1; }
  bool contains(std::int64_t index) const { return index >= first && index <= last; }
};

// The lattice indices whose coordinate lies in [min, max] (a point on a face counts as
// inside, with a tolerance of 1e-6 dp against round-off in min/dp).
IndexRange lattice_range_inside(double min, double max, double dp);

// A box of lattice indices: the product of three ranges.
struct LatticeBox {
  std::array<IndexRange, 3> axes;

  bool empty() const { return axes[0].empty() || axes[1].empty() || axes[2].empty(); }
  std::uint64_t count() const {
    return empty()
               ? 0
               : static_cast<std::uint64_t>(axes[0].count()) * axes[1].count() * axes[2].count();
  }
  bool contains(const LatticeIndex& index) const {
    return axes[0].contains(index[0]) && axes[1].contains(index[1]) && axes[2].contains(index[2]);
  }
};

// Lattice indices packed into one 64-bit key whose order is the lattice order of particles.bin:
// z, then y, then x ascending. 21 bits per axis, so |index| < 2^20 (about a million particles
// along each axis).
inline constexpr int kLatticeKeyBits = 21;
inline constexpr std::int64_t kLatticeIndexLimit = std::int64_t{1} << (kLatticeKeyBits - 1);

inline bool index_fits_key(std::int64_t index) {
  return index >= -kLatticeIndexLimit && index < kLatticeIndexLimit;
}
inline std::uint64_t pack_lattice_key(const LatticeIndex& index) {
  const auto biased = [](std::int64_t value) {
    return static_cast<std::uint64_t>(value + kLatticeIndexLimit);
  };
  return (biased(index[2]) << (2 * kLatticeKeyBits)) | (biased(index[1]) << kLatticeKeyBits) |
         biased(index[0]);
}
inline LatticeIndex unpack_lattice_key(std::uint64_t key) {
  const std::uint64_t mask = (std::uint64_t{1} << kLatticeKeyBits) - 1;
  return {static_cast<std::int64_t>(key & mask) - kLatticeIndexLimit,
          static_cast<std::int64_t>((key >> kLatticeKeyBits) & mask) - kLatticeIndexLimit,
          static_cast<std::int64_t>(key >> (2 * kLatticeKeyBits)) - kLatticeIndexLimit};
}

}  // namespace scree::gencase
