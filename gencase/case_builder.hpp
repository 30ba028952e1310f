// Turns a CaseDescription into the case directory contents (resolved parameters + initial
// particles), entirely in memory: nothing is written until everything has been built and
// checked, so a bad case never leaves a partial case directory.
//
// Precedence where shapes (boxes and meshes) overlap, independent of their order in the file:
//   * boundary wins over fluid: a lattice point inside any boundary shape is a boundary particle;
//   * bodies win over fluid; a body overlapping a boundary shape or another body is an error
//     naming both;
//   * void removes fluid (only fluid: walls and bodies are never removed by a void);
//   * overlapping boundary (or fluid) shapes place one particle per lattice point; a fluid point
//     covered by several fluid boxes takes its density from the first of them in the file
//     (fluid meshes start at rhop0).
// Particle order in particles.bin: boundary particles first, then each body (index 0, 1, ... in
// the order of the body meshes in the file), then fluid, each in lattice order (z, then y, then
// x ascending); ids are 0..N-1 in that order. parameters.txt's boundary_count counts walls and
// bodies (every non-fluid particle); bodies.txt (solver/io/body_table.hpp) lists the bodies.
#pragma once

#include <cstdint>
#include <vector>

#include "gencase/case_description.hpp"
#include "gencase/debris_report.hpp"
#include "gencase/mesh_shapes.hpp"
#include "solver/io/case_directory.hpp"

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
#include "gencase/body_surfaces.hpp"
#endif

namespace scree::gencase {

struct GenerationStatistics {
  std::uint64_t boundary_count = 0;  // wall particles (boxes and meshes)
  std::uint64_t body_count = 0;      // body particles, all bodies
  std::uint64_t fluid_count = 0;
  std::uint64_t fluid_removed_by_boundary = 0;  // fluid points taken by a boundary shape
  std::uint64_t fluid_removed_by_body = 0;      // fluid points taken by a body
  std::uint64_t fluid_removed_by_void = 0;      // fluid points removed by a void shape
  // Per box and per mesh of the file: the particles it placed (void: the fluid points it removed).
  std::vector<std::uint64_t> particles_per_box;
  std::vector<std::uint64_t> particles_per_mesh;
  std::vector<MeshSummary> meshes;   // per mesh of the file: repairs, volume, size warning
  std::vector<DebrisReport> debris;  // per <debris> of the file (debris_report.hpp)
};

struct GeneratedCase {
  io::CaseData data;
  GenerationStatistics statistics;
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  // Every body's surface at t = 0, for <case>/body_surfaces.vtp (meshes and generated rocks).
  std::vector<BodySurface> body_surfaces;
#endif
};

// Throws GencaseError naming the element at fault (fluid outside the domain, no fluid, a mesh
// in a build without geometry, ...).
GeneratedCase build_case(const CaseDescription& description);

}  // namespace scree::gencase
