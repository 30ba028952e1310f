// The memory check of scree-gencase: before the particles are generated (and before the preview
// is built) the memory they will take is estimated from the lattice counts of the shapes and
// compared with what the machine has available (MemAvailable in /proc/meminfo), so that a case
// too fine for the machine stops at once with the numbers instead of being killed halfway.
//
// Bytes per particle (case_builder.cpp, case_preview.cpp):
//   * the initial frame: id (4) + kind (4) + position (3 x 8) + velocity (3 x 4) + density (4)
//     = 48 bytes per particle;
//   * while generating: a lattice key (8 bytes) per boundary point and a (key, source) pair
//     (16 bytes) per fluid point, reserved for every point of the shapes (an upper bound:
//     overlaps and voids are removed later);
//   * the preview (preview.vtp): VTK's points, vertex cells and material array besides the
//     frame, 40 bytes per particle (measured: peak resident memory of scree-gencase grows by
//     about 64 bytes per particle without the preview and about 85 with it).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "gencase/gencase_error.hpp"

namespace scree::gencase {

inline constexpr std::uint64_t kFrameBytesPerParticle = 48;
inline constexpr std::uint64_t kBoundaryKeyBytes = 8;
inline constexpr std::uint64_t kFluidPointBytes = 16;
inline constexpr std::uint64_t kPreviewBytesPerParticle = 40;

struct MemoryEstimate {
  std::uint64_t particles = 0;  // at most this many particles
  std::uint64_t bytes = 0;      // saturates at UINT64_MAX
};

// Generation: `boundary`, `body` and `fluid` are the lattice points of the shapes of each kind
// (before overlaps are removed).
MemoryEstimate estimate_generation_memory(std::uint64_t boundary, std::uint64_t body,
                                          std::uint64_t fluid);

// The preview of `particles` particles, besides the frame already in memory.
MemoryEstimate estimate_preview_memory(std::uint64_t particles);

// MemAvailable of a /proc/meminfo text, in bytes; nullopt when the line is missing or damaged.
std::optional<std::uint64_t> parse_mem_available(const std::string& meminfo_text);

// MemAvailable of `meminfo_path` (default /proc/meminfo); nullopt when it cannot be read (not
// Linux): the check is then skipped.
std::optional<std::uint64_t> read_available_memory(
    const std::string& meminfo_path = "/proc/meminfo");

// "12.3 GiB" (or MiB, KiB, bytes).
std::string format_bytes(std::uint64_t bytes);

// Throws GencaseError at `location` when `estimate` needs more than `available` bytes, with the
// particle count, both byte counts and what to change. `what` names the step ("generating the
// particles"), `remedy` what to change. Does nothing when `available` is unknown.
void require_memory(const MemoryEstimate& estimate, std::optional<std::uint64_t> available,
                    const SourceLocation& location, const std::string& what,
                    const std::string& remedy);

// The remedy of a case too fine for the machine: a larger dp (the count falls as 1/dp^3 in
// 3D, 1/dp^2 in 2D) or smaller shapes.
std::string coarsen_remedy(double dp, int dimensions);

}  // namespace scree::gencase
