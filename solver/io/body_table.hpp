// The body table of a case directory, "<case>/bodies.txt": one record per rigid body, written by
// scree-gencase and read (when present) by read_case_directory. Text, one "key = value" per line,
// '#' comments, one "[body N]" section per body with N = 0, 1, ... in order:
//
//   # scree body table, format 1 (solver/io/body_table.hpp)
//   format = 1
//   body_count = 1
//   [body 0]
//   name = boulder                     unique, letters/digits/_-.
//   material = granite                 a name in the materials XML (checked by the bodies issue)
//   density = 2650                     kg/m^3
//   fill = solid                       solid | shell
//   layers = 0                         shell thickness in particle layers (0 for solid)
//   particle_count = 1234              particles of kind body with this index in particles.bin
//   solid_point_count = 1234           lattice points inside the surface (= particle_count when
//                                      solid; a shell keeps only the outer layers but the mass
//                                      properties are those of the full solid either way)
//   particles.volume = ...             solid_point_count dp^3, m^3
//   particles.mass = ...               density dp^3 per lattice point, kg
//   particles.centre = x y z           centre of mass of the lattice points, m
//   particles.inertia = 9 numbers      inertia tensor about that centre, row by row, kg m^2
//                                      (exact for the discretized body: sum of point masses)
//   mesh.volume / mesh.mass / mesh.centre / mesh.inertia   the same from the continuous mesh
//   mesh.file = scans/boulder.stl      as written in the case XML (relative to its folder)
//   mesh.units = mm                    m | cm | mm
//   mesh.scale = sx sy sz              placement: scale, then rotate_deg (about fixed x, then
//   mesh.rotate_deg = rx ry rz         y, then z: R = Rz Ry Rx), then translate (m)
//   mesh.translate = tx ty tz
//
// Body particles are counted in parameters.txt's boundary_count (every non-fluid particle).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace scree::io {

struct BodyMassProperties {
  double volume = 0.0;                                          // m^3
  double mass = 0.0;                                            // kg
  std::array<double, 3> centre = {0, 0, 0};                     // centre of mass, m
  std::array<double, 9> inertia = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // about the centre, row-major
};

struct BodyRecord {
  std::uint32_t index = 0;
  std::string name;
  std::string material;
  double density = 0.0;
  std::string fill = "solid";  // solid | shell
  int layers = 0;
  std::uint64_t particle_count = 0;
  std::uint64_t solid_point_count = 0;
  BodyMassProperties particles;  // from the lattice points
  BodyMassProperties mesh;       // from the continuous mesh
  std::string mesh_file;
  std::string mesh_units = "m";
  std::array<double, 3> scale = {1, 1, 1};
  std::array<double, 3> rotate_degrees = {0, 0, 0};
  std::array<double, 3> translate = {0, 0, 0};
};

struct BodyTable {
  std::vector<BodyRecord> bodies;  // bodies[i].index == i
};

std::string body_table_path(const std::string& case_directory);

std::string format_body_table(const BodyTable& table);
// Strict: unknown or repeated keys, missing keys, sections out of order and bad numbers throw
// std::invalid_argument naming `source` and the line.
BodyTable parse_body_table(const std::string& text, const std::string& source);

void write_body_table(const std::string& path, const BodyTable& table);  // atomic
BodyTable read_body_table(const std::string& path);

}  // namespace scree::io
