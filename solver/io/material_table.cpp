#include "solver/io/material_table.hpp"

#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"
#include "solver/io/key_value_text.hpp"

namespace scree::io {

namespace {

constexpr int kMaterialTableFormat = 1;

// The one list of each record's keys: format and parse both walk it.
template <class Record, class Visitor>
void visit_material(Record& material, Visitor&& visit) {
  visit("name", material.name);
  visit("young_modulus", material.young_modulus);
  visit("poisson_ratio", material.poisson_ratio);
  visit("restitution", material.restitution);
  visit("kinetic_friction", material.kinetic_friction);
  visit("static_friction", material.static_friction);
  visit("density", material.density);
}

template <class Record, class Visitor>
void visit_pair(Record& pair, Visitor&& visit) {
  visit("a", pair.a);
  visit("b", pair.b);
  visit("restitution", pair.restitution);
  visit("kinetic_friction", pair.kinetic_friction);
  visit("static_friction", pair.static_friction);
}

struct Section {
  std::string title;  // "material 0"
  int line = 0;
  std::map<std::string, KeyValueEntry> entries;
};

int line_of(const Section& section, const std::string& key) {
  const auto found = section.entries.find(key);
  return found == section.entries.end() ? section.line : found->second.line;
}

// Restitution in (0, 1], frictions >= 0 with static >= kinetic: shared by materials and pairs.
void check_contact_coefficients(const Section& section, const std::string& source,
                                double restitution, double kinetic_friction,
                                double static_friction) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    fail_at(source, line_of(section, "restitution"),
            "restitution must be in (0, 1] (1: elastic; Restt in the materials XML)");
  if (!(kinetic_friction >= 0.0))
    fail_at(source, line_of(section, "kinetic_friction"), "kinetic_friction must be >= 0");
  if (!(static_friction >= kinetic_friction))
    fail_at(source, line_of(section, "static_friction"),
            "static_friction must be >= kinetic_friction (a body starts sliding at the static "
            "coefficient and slides at the kinetic one)");
}

}  // namespace

const MaterialRecord* MaterialTable::find(const std::string& name) const {
  const int index = index_of(name);
  return index < 0 ? nullptr : &materials[static_cast<std::size_t>(index)];
}

int MaterialTable::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string material_table_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "materials.txt").string();
}

std::string format_material_table(const MaterialTable& table) {
  std::ostringstream out;
  out << "# scree material table, format " << kMaterialTableFormat
      << " (solver/io/material_table.hpp)\n"
      << "# SI units: young_modulus Pa, density kg/m^3; restitution, frictions and poisson_ratio\n"
      << "# are dimensionless. Written by scree-gencase from the case's materials XML.\n"
      << "format = " << kMaterialTableFormat << "\n"
      << "wall_material = " << table.wall_material << "\n"
      << "material_count = " << table.materials.size() << "\n"
      << "pair_count = " << table.pairs.size() << "\n";
  const auto write_entry = [&](const std::string& key, const auto& value) {
    out << key << " = ";
    format_value(out, value);
    out << '\n';
  };
  for (std::size_t i = 0; i < table.materials.size(); ++i) {
    out << "[material " << i << "]\n";
    visit_material(table.materials[i], write_entry);
  }
  for (std::size_t i = 0; i < table.pairs.size(); ++i) {
    out << "[pair " << i << "]\n";
    visit_pair(table.pairs[i], write_entry);
  }
  return out.str();
}

MaterialTable parse_material_table(const std::string& text, const std::string& source) {
  std::map<std::string, KeyValueEntry> header;
  std::vector<Section> material_sections;
  std::vector<Section> pair_sections;
  Section* current = nullptr;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    if (content.front() == '[') {
      const std::string next_material =
          "[material " + std::to_string(material_sections.size()) + "]";
      const std::string next_pair = "[pair " + std::to_string(pair_sections.size()) + "]";
      if (content == next_material && pair_sections.empty()) {
        material_sections.push_back(
            {next_material.substr(1, next_material.size() - 2), line_number, {}});
        current = &material_sections.back();
      } else if (content == next_pair) {
        pair_sections.push_back({next_pair.substr(1, next_pair.size() - 2), line_number, {}});
        current = &pair_sections.back();
      } else {
        fail_at(source, line_number,
                "'" + content + "' where '" + next_material + "' or '" + next_pair +
                    "' was expected (materials first, then pairs, numbered from 0)");
      }
      continue;
    }
    const auto equals = content.find('=');
    if (equals == std::string::npos)
      fail_at(source, line_number, "'" + content + "' is not 'key = value'");
    const std::string key = trim(content.substr(0, equals));
    auto& entries = current ? current->entries : header;
    if (entries.count(key)) fail_at(source, line_number, "key '" + key + "' given twice");
    entries[key] = {trim(content.substr(equals + 1)), line_number};
  }

  int format = 0;
  std::uint64_t material_count = 0;
  std::uint64_t pair_count = 0;
  MaterialTable table;
  const auto header_line = [&](const std::string& key) {
    return header.count(key) ? header.at(key).line : 0;
  };
  for (const auto& [key, entry] : header) {
    if (key == "format") {
      parse_value(entry, format, source, key);
    } else if (key == "wall_material") {
      parse_value(entry, table.wall_material, source, key);
    } else if (key == "material_count") {
      parse_value(entry, material_count, source, key);
    } else if (key == "pair_count") {
      parse_value(entry, pair_count, source, key);
    } else {
      fail_at(source, entry.line, "unknown key '" + key + "' before the first [material 0]");
    }
  }
  if (format != kMaterialTableFormat)
    fail_at(source, header_line("format"),
            "format " + std::to_string(format) + " is not the format this build reads (" +
                std::to_string(kMaterialTableFormat) + ")");
  if (table.wall_material.empty()) fail_at(source, 0, "no 'wall_material'");
  if (material_count != material_sections.size())
    fail_at(source, header_line("material_count"),
            "material_count = " + std::to_string(material_count) + " but " +
                std::to_string(material_sections.size()) + " [material N] sections follow");
  if (pair_count != pair_sections.size())
    fail_at(source, header_line("pair_count"),
            "pair_count = " + std::to_string(pair_count) + " but " +
                std::to_string(pair_sections.size()) + " [pair N] sections follow");

  for (const Section& section : material_sections) {
    MaterialRecord material;
    parse_section_record(section.entries, section.line, section.title, source, material,
                         [](auto& record, auto&& visit) { visit_material(record, visit); });
    if (table.find(material.name))
      fail_at(source, line_of(section, "name"), "material '" + material.name + "' given twice");
    if (!(material.young_modulus > 0.0))
      fail_at(source, line_of(section, "young_modulus"), "young_modulus must be positive (Pa)");
    if (!(material.poisson_ratio >= 0.0 && material.poisson_ratio < 0.5))
      fail_at(source, line_of(section, "poisson_ratio"), "poisson_ratio must be in [0, 0.5)");
    if (!(material.density > 0.0))
      fail_at(source, line_of(section, "density"), "density must be positive (kg/m^3)");
    check_contact_coefficients(section, source, material.restitution, material.kinetic_friction,
                               material.static_friction);
    table.materials.push_back(material);
  }
  if (!table.find(table.wall_material))
    fail_at(source, header_line("wall_material"),
            "wall_material '" + table.wall_material + "' is not one of the materials below");
  for (const Section& section : pair_sections) {
    MaterialPairRecord pair;
    parse_section_record(section.entries, section.line, section.title, source, pair,
                         [](auto& record, auto&& visit) { visit_pair(record, visit); });
    for (const std::string* name : {&pair.a, &pair.b}) {
      if (!table.find(*name))
        fail_at(source, line_of(section, name == &pair.a ? "a" : "b"),
                "material '" + *name + "' of [" + section.title + "] is not in the table");
    }
    for (const MaterialPairRecord& other : table.pairs) {
      if ((other.a == pair.a && other.b == pair.b) || (other.a == pair.b && other.b == pair.a))
        fail_at(source, section.line, "the pair " + pair.a + "/" + pair.b + " is given twice");
    }
    check_contact_coefficients(section, source, pair.restitution, pair.kinetic_friction,
                               pair.static_friction);
    table.pairs.push_back(pair);
  }
  return table;
}

void write_material_table(const std::string& path, const MaterialTable& table) {
  write_file_atomically(path, format_material_table(table));
}

MaterialTable read_material_table(const std::string& path) {
  return parse_material_table(read_whole_file(path), path);
}

}  // namespace scree::io
