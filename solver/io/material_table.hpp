// The material table of a case directory, "<case>/materials.txt": the materials of the bodies and
// walls, resolved by scree-gencase from the materials XML (the seed's <property name=...> format)
// so that the solver needs no XML library. Text, "key = value" per line, '#' comments:
//
//   # scree material table, format 1 (solver/io/material_table.hpp)
//   format = 1
//   wall_material = concrete            a material below: what fixed walls are made of
//   material_count = 2
//   pair_count = 1
//   [material 0]
//   name = granite
//   young_modulus = 5e10                Young_Modulus, Pa
//   poisson_ratio = 0.25                PoissonRatio, in [0, 0.5)
//   restitution = 0.8                   Restt, normal restitution coefficient in (0, 1]
//   kinetic_friction = 0.6              Kfric, Coulomb coefficient while sliding
//   static_friction = 0.7               Sfric (>= kinetic_friction), to start sliding
//   density = 2650                      kg/m^3
//   [pair 0]                            optional: explicit properties of one pair of materials
//   a = granite                         (either order); without one the pair rule of
//   b = concrete                        solver/bodies/contact_pair.hpp applies
//   restitution = 0.5
//   kinetic_friction = 0.55
//   static_friction = 0.6
#pragma once

#include <string>
#include <vector>

namespace scree::io {

struct MaterialRecord {
  std::string name;
  double young_modulus = 0.0;
  double poisson_ratio = 0.0;
  double restitution = 0.0;
  double kinetic_friction = 0.0;
  double static_friction = 0.0;
  double density = 0.0;
};

struct MaterialPairRecord {
  std::string a;
  std::string b;
  double restitution = 0.0;
  double kinetic_friction = 0.0;
  double static_friction = 0.0;
};

struct MaterialTable {
  std::string wall_material;
  std::vector<MaterialRecord> materials;
  std::vector<MaterialPairRecord> pairs;

  // The material of that name, or nullptr.
  const MaterialRecord* find(const std::string& name) const;
  // Index of the material of that name, or -1.
  int index_of(const std::string& name) const;
};

std::string material_table_path(const std::string& case_directory);

std::string format_material_table(const MaterialTable& table);
// Strict: unknown, repeated or missing keys, duplicate names, non-physical values (E <= 0,
// nu outside [0, 0.5), e outside (0, 1], friction < 0, static < kinetic), a pair or the walls
// naming an unknown material all throw std::invalid_argument naming `source` and the line.
MaterialTable parse_material_table(const std::string& text, const std::string& source);

void write_material_table(const std::string& path, const MaterialTable& table);  // atomic
MaterialTable read_material_table(const std::string& path);

}  // namespace scree::io
