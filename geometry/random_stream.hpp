// Portable random numbers for debris fields: the same seed gives the same numbers with every
// compiler and standard library (std:: distributions are implementation-defined and differ).
//
// Generator: SplitMix64 (G. L. Steele, D. Lea, C. H. Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014; the constants of Vigna's reference C implementation,
// prng.di.unimi.it/splitmix64.c): a 64-bit counter advanced by the golden-ratio increment and
// hashed by a variant of MurmurHash3's finalizer. Doubles in [0, 1) take the top 53 bits times
// 2^-53 (exactly representable, every value equally likely).
//
// Uniform rotations: a point uniform in the unit 4-ball by rejection (G. Marsaglia, "Choosing a
// point from the surface of a sphere", Ann. Math. Stat. 43 (1972) 645-646, in four dimensions),
// normalized, is uniform on S^3; a unit quaternion uniform on S^3 is a rotation uniform (Haar
// measure) on SO(3) (K. Shoemake, "Uniform random rotations", Graphics Gems III, 1992). Only
// +, -, *, / and sqrt are used (correctly rounded in IEEE 754), never sin, cos or log, whose
// last bits differ between math libraries: the same seed gives the same rotation everywhere.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

namespace scree::geometry {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next_integer() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next_integer() >> 11) * 0x1.0p-53; }
  /// Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Uniform in {0, ..., count - 1}, count > 0 (Lemire's multiply-shift would be unbiased too;
  /// the modulo bias here is below 2^-40 for any count under 2^24).
  std::uint64_t index(std::uint64_t count) { return next_integer() % count; }

  /// A rotation uniform on SO(3) (Marsaglia 1972 / Shoemake 1992, above), as a unit quaternion.
  Eigen::Quaterniond rotation() {
    for (;;) {
      const double w = uniform(-1, 1), x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
      const double norm_squared = w * w + x * x + y * y + z * z;
      if (norm_squared > 1.0 || norm_squared < 1e-12) continue;  // accepted with p = pi^2/32
      const double norm = std::sqrt(norm_squared);
      return Eigen::Quaterniond(w / norm, x / norm, y / norm, z / norm);  // (w, x, y, z)
    }
  }

 private:
  std::uint64_t state_;
};

/// A seed for the `stream`-th independent sub-stream of `seed` (one SplitMix64 step of a mixed
/// value), so that e.g. shape generation and placement do not share numbers.
inline std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream) {
  RandomStream mixer(seed ^ (0xd1b54a32d192ed03ULL * (stream + 1)));
  return mixer.next_integer();
}

}  // namespace scree::geometry
