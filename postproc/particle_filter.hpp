// Which particles to keep: by type (fluid, boundary, body) and by an axis-aligned region.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "postproc/particle_view.hpp"

namespace scree::postproc {

struct ParticleFilter {
  std::array<bool, 3> keep_type = {true, true, true};  // indexed by ParticleType
  bool has_region = false;
  std::array<double, 3> region_min = {0, 0, 0};
  std::array<double, 3> region_max = {0, 0, 0};

  // True when every particle passes (no copy of the selection needed).
  bool keeps_everything() const;
  bool keeps(const ParticleView& particles, std::uint64_t index) const;
  // A short text that changes whenever the filter does (to tell stale outputs).
  std::string signature() const;
};

// "fluid,boundary,body" (any subset, comma-separated). Throws std::invalid_argument naming the
// unknown word.
std::array<bool, 3> parse_particle_types(const std::string& text);

// Indices of the kept particles, ascending.
std::vector<std::uint32_t> select_particles(const ParticleView& particles,
                                            const ParticleFilter& filter);

}  // namespace scree::postproc
