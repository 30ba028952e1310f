// Turns a CaseDescription into the case directory contents (resolved parameters + initial
// particles), entirely in memory: nothing is written until everything has been built and
// checked, so a bad case never leaves a partial case directory.
//
// Precedence where shapes overlap (independent of the order of the boxes in the file):
//   * boundary wins over fluid: a lattice point inside any boundary shape is a boundary particle;
//   * void removes fluid (only fluid: walls are never removed by a void);
//   * overlapping boundary (or fluid) boxes place one particle per lattice point; a fluid point
//     covered by several fluid boxes takes its density from the first of them in the file.
// Particle order in particles.bin: boundary particles first, then fluid, each in lattice order
// (z, then y, then x ascending); ids are 0..N-1 in that order.
#pragma once

#include <cstdint>
#include <vector>

#include "gencase/case_description.hpp"
#include "solver/io/case_directory.hpp"

namespace scree::gencase {

struct GenerationStatistics {
  std::uint64_t boundary_count = 0;
  std::uint64_t fluid_count = 0;
  std::uint64_t fluid_removed_by_boundary = 0;  // fluid points taken by a boundary shape
  std::uint64_t fluid_removed_by_void = 0;      // fluid points removed by a void box
  // Per box of the file: the particles it placed (a void box: the fluid points it removed).
  std::vector<std::uint64_t> particles_per_box;
};

struct GeneratedCase {
  io::CaseData data;
  GenerationStatistics statistics;
};

// Throws GencaseError naming the element at fault (fluid outside the domain, no fluid, a mesh
// in a build without geometry, ...).
GeneratedCase build_case(const CaseDescription& description);

}  // namespace scree::gencase
