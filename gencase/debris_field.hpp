// A <debris> element turned into rigid bodies (issue 5), with the geometry library:
//   1. the grain-size curve (CSV, Fuller or Rosin-Rammler; geometry/grain_size_curve.hpp),
//      truncated below max(min_size_dp dp, its smallest size): the finer mass is left out and
//      reported;
//   2. the rock shapes (scans imported and repaired, or procedural rocks), each normalized to
//      size 1 (geometry/debris_shapes.hpp; sieve = intermediate axis, or equivalent sphere);
//   3. the rocks drawn by mass per sieve interval (geometry/debris_sampling.hpp) for the mass
//      asked (volume x density, mass, or fraction x region volume x density);
//   4. placed largest first at uniform random rotations without overlap with each other or with
//      anything `blocked`, with `clearance` empty lattice layers (geometry/debris_placement.hpp);
//   5. one body per rock: its lattice points (every point inside, or with fill="shell" the
//      outer `layers` of them: lattice_shell.hpp), the mass
//      properties of the points and of the placed mesh, the placed surface (for
//      body_surfaces.vtp), and the report (target vs achieved curve, D-values, rock table).
// Built only with the geometry library (SCREE_GENCASE_HAVE_GEOMETRY).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gencase/case_description.hpp"
#include "gencase/debris_report.hpp"
#include "gencase/lattice.hpp"
#include "geometry/mesh.hpp"
#include "solver/io/body_table.hpp"

namespace scree::gencase {

struct DebrisRock {
  io::BodyRecord record;            // particle_count = the particles (keys)
  std::vector<std::uint64_t> keys;  // sorted lattice keys (lattice.hpp) of the particles
  // Every point of the solid rock (= keys with fill solid; a shell's keys are a subset): what
  // fluid, walls and other rocks may not occupy.
  std::vector<std::uint64_t> solid_keys;
  geometry::Mesh surface;  // placed, world coordinates at t = 0
};

struct DebrisField {
  std::vector<DebrisRock> rocks;  // in body order (largest first)
  DebrisReport report;
};

// `blocked`: lattice points no rock may come within the clearance of (walls, other bodies,
// voids). Bodies are numbered from `first_body_index`. Throws GencaseError at the element.
DebrisField build_debris_field(const DebrisDescription& description,
                               const io::CaseParameters& parameters,
                               const std::function<bool(const LatticeIndex&)>& blocked,
                               std::uint32_t first_body_index);

}  // namespace scree::gencase
