// What a debris field did (debris_field.hpp), in types without the geometry library so that the
// builder's results carry it everywhere: the target and achieved grain-size curves, the rock
// table, and the files it adds to the case directory:
//   <case>/debris_NAME_rocks.csv        one row per rock: body index, name, shape, size, volume,
//                                       mass (mesh and particles), centre, orientation
//   <case>/debris_NAME_curve.csv        target and achieved cumulative mass at each sieve
//   <case>/debris_NAME_curve.png        target vs achieved curve (gnuplot; with postproc only)
//   <case>/debris_shapes/NAME_shape_NN.stl  the normalized shapes (size measure 1, centre of
//                                       mass at 0, metres) that bodies.txt's mesh.file names
//                                       (relative to the case directory) with scale = size,
//                                       rotate_deg and translate = the rock's pose
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "gencase/gencase_error.hpp"
#include "geometry/grain_size_curve.hpp"

namespace scree::gencase {

struct DebrisRockRow {
  std::uint32_t body = 0;  // index in bodies.txt
  std::string name;
  std::uint32_t shape = 0;
  double size = 0, volume = 0, mass = 0;  // m, m^3, kg (the continuous rock)
  double particle_mass = 0;               // kg, its lattice particles
  std::uint64_t particles = 0;
  std::array<double, 3> centre = {0, 0, 0};          // of mass, m
  std::array<double, 4> quaternion = {1, 0, 0, 0};   // w x y z: body frame -> world
  std::array<double, 3> rotate_degrees = {0, 0, 0};  // the same as R = Rz Ry Rx
};

struct DebrisShapeMesh {
  std::string source;  // scan file or "procedural seed N"
  std::string file;    // relative to the case directory
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
  double volume_per_size_cubed = 0;
};

struct DebrisReport {
  std::string name;
  SourceLocation location;
  std::string material;
  double density = 0;
  std::string curve;  // what the curve is, for the summary
  bool sphere_size = false;
  double cut_size = 0;        // m: max(min_size_dp dp, the curve's smallest size)
  double fines_fraction = 0;  // of the mass, finer than cut_size: left out
  double requested_mass = 0;  // kg, the whole amount asked for (fines included)
  double target_mass = 0;     // kg, requested without the fines
  double drawn_mass = 0, placed_mass = 0, placed_particle_mass = 0;
  std::size_t drawn_count = 0, placed_count = 0, unplaced_count = 0, too_small_count = 0;
  std::uint64_t trials = 0, exact_checks = 0;
  double region_volume = 0;  // m^3
  double seconds_shapes = 0, seconds_sampling = 0, seconds_placement = 0;
  // At the sieves of the target (truncated) curve: cumulative mass fractions.
  std::vector<double> sieves, target, drawn, placed, particles;
  double deviation_drawn = 0, deviation_placed = 0,
         deviation_particles = 0;  // max |achieved - target|
  geometry::GrainSizeStatistics target_statistics, placed_statistics;
  std::vector<DebrisRockRow> rocks;
  std::vector<DebrisShapeMesh> shapes;
};

void print_debris_summary(std::ostream& out, const DebrisReport& report);
// Lines for stderr (a region that could not hold the amount, rocks too small to resolve).
std::vector<std::string> debris_warnings(const DebrisReport& report);

std::string format_debris_rock_table(const DebrisReport& report);
std::string format_debris_curve_table(const DebrisReport& report);

// Writes the files above into `case_directory` (removing those of an earlier run first).
// Returns notes for the summary (e.g. "no PNG: built without postproc").
std::vector<std::string> write_debris_outputs(const std::string& case_directory,
                                              const std::vector<DebrisReport>& reports);

}  // namespace scree::gencase
