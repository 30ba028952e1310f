// A case directory, as written by scree-gencase and read by scree-solver (docs/formats.md):
//   <case>/parameters.txt   resolved parameters (CaseParameters)
//   <case>/particles.bin    the initial particles, a frame file (fields id, kind, position,
//                           velocity, density)
//   <case>/bodies.txt       optional: the rigid bodies (solver/io/body_table.hpp)
//   <case>/materials.txt    with bodies: their materials and the walls'
//   (solver/io/material_table.hpp)
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "solver/io/body_table.hpp"
#include "solver/io/case_parameters.hpp"
#include "solver/io/frame.hpp"
#include "solver/io/frame_range.hpp"
#include "solver/io/material_table.hpp"

namespace scree::io {

std::string case_parameters_path(const std::string& case_directory);
std::string case_particles_path(const std::string& case_directory);

struct CaseData {
  CaseParameters parameters;
  Frame particles;
  std::optional<BodyTable> bodies;         // bodies.txt; absent when the case has no bodies
  std::optional<MaterialTable> materials;  // materials.txt; written by gencase with bodies
  // `particles` is this rank's share of particles.bin, not all of it (the overload below).
  bool particles_are_share = false;
  // With a share and bodies: the wall and body particles of every share (fields id, kind,
  // position), from which the body system is built; empty otherwise.
  Frame solids;
  // The particles the body system is built from: every wall and body particle.
  const Frame& solid_source() const { return particles_are_share ? solids : particles; }
};

// Adds `count` values of every rank in place (MPI_Allreduce); every rank gets the same bits.
using RankSum = std::function<void(double* values, std::size_t count)>;

// Creates the folder if needed and writes both files atomically.
void write_case_directory(const std::string& case_directory, const CaseData& data);
// Writes bodies.txt (materials.txt) too when `bodies` (`materials`) is set, and removes a stale
// one when it is not.
// Reads and checks both files (particle count and fields against the parameters) and bodies.txt
// when present (its particle count per body against the body particles of particles.bin), and
// materials.txt when present (every body's material must be in it).
CaseData read_case_directory(const std::string& case_directory);
// The same on several ranks, each reading about 1/R of particles.bin (docs/distributed.md,
// "Start"): rank `share` of `share_count` keeps only its index range of the particles
// (read_frame_share; the whole file's CRC-32 checked with the other ranks through `sum`) and
// particles_are_share is set. With bodies the wall and body particles of every share are
// gathered into `solids` (the body system needs all of them; the fluid, most of a case, stays
// shared), and the particle count per body is checked on them. Collective: every rank calls it.
CaseData read_case_directory(const std::string& case_directory, int share, int share_count,
                             const RankSum& sum);

// The wall and body particles (id, kind, position) of every rank's `share`, in rank order, on
// every rank, through `sum` (each rank fills its rows of a zeroed table). Collective.
Frame gather_solids(const Frame& share, int rank, int rank_count, const RankSum& sum);

}  // namespace scree::io
