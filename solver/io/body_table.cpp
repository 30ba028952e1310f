#include "solver/io/body_table.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"
#include "solver/io/key_value_text.hpp"

namespace scree::io {

namespace {

constexpr int kBodyTableFormat = 1;

// The one list of a record's keys: format and parse both walk it, so they cannot drift apart.
template <class Record, class Visitor>
void visit_body_record(Record& body, Visitor&& visit) {
  visit("name", body.name);
  visit("material", body.material);
  visit("density", body.density);
  visit("fill", body.fill);
  visit("layers", body.layers);
  visit("particle_count", body.particle_count);
  visit("solid_point_count", body.solid_point_count);
  for (auto* properties : {&body.particles, &body.mesh}) {
    const std::string prefix = properties == &body.particles ? "particles." : "mesh.";
    visit(prefix + "volume", properties->volume);
    visit(prefix + "mass", properties->mass);
    visit(prefix + "centre", properties->centre);
    visit(prefix + "inertia", properties->inertia);
  }
  visit("mesh.file", body.mesh_file);
  visit("mesh.units", body.mesh_units);
  visit("mesh.scale", body.scale);
  visit("mesh.rotate_deg", body.rotate_degrees);
  visit("mesh.translate", body.translate);
}

// Fills `body` from the entries of its section; every key is required, none may be unknown.
void parse_body_section(const std::map<std::string, KeyValueEntry>& entries, int section_line,
                        const std::string& source, BodyRecord& body) {
  parse_section_record(entries, section_line, "body " + std::to_string(body.index), source, body,
                       [](auto& record, auto&& visit) { visit_body_record(record, visit); });
  if (!(body.density > 0)) fail_at(source, entries.at("density").line, "density must be positive");
  if (body.fill != "solid" && body.fill != "shell")
    fail_at(source, entries.at("fill").line, "fill must be solid or shell");
  if (body.particle_count > body.solid_point_count) {
    fail_at(source, entries.at("particle_count").line, "particle_count exceeds solid_point_count");
  }
}

}  // namespace

std::string body_table_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "bodies.txt").string();
}

std::string format_body_table(const BodyTable& table) {
  std::ostringstream out;
  out << "# scree body table, format " << kBodyTableFormat << " (solver/io/body_table.hpp)\n"
      << "# One [body N] section per rigid body. particles.*: mass properties of the body's\n"
      << "# lattice points (density dp^3 each; exact for the discretized body, what the solver\n"
      << "# integrates); mesh.*: the same of the continuous mesh, for comparison. Inertia tensors\n"
      << "# are about the centre of mass, row by row, kg m^2. Placement: scale, then rotate_deg\n"
      << "# about fixed x, then y, then z (R = Rz Ry Rx), then translate (m).\n"
      << "format = " << kBodyTableFormat << "\n"
      << "body_count = " << table.bodies.size() << "\n";
  for (std::size_t i = 0; i < table.bodies.size(); ++i) {
    if (table.bodies[i].index != i)
      throw std::invalid_argument("body table: body " + std::to_string(i) + " has index " +
                                  std::to_string(table.bodies[i].index));
    out << "[body " << i << "]\n";
    visit_body_record(table.bodies[i], [&](const std::string& key, const auto& value) {
      out << key << " = ";
      format_value(out, value);
      out << '\n';
    });
  }
  return out.str();
}

BodyTable parse_body_table(const std::string& text, const std::string& source) {
  std::map<std::string, KeyValueEntry> header;
  std::vector<std::map<std::string, KeyValueEntry>> sections;
  std::vector<int> section_lines;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    if (content.front() == '[') {
      const std::string expected = "[body " + std::to_string(sections.size()) + "]";
      if (content != expected)
        fail_at(source, line_number, "'" + content + "' where '" + expected + "' was expected");
      sections.emplace_back();
      section_lines.push_back(line_number);
      continue;
    }
    const auto equals = content.find('=');
    if (equals == std::string::npos)
      fail_at(source, line_number, "'" + content + "' is not 'key = value'");
    const std::string key = trim(content.substr(0, equals));
    auto& entries = sections.empty() ? header : sections.back();
    if (entries.count(key)) fail_at(source, line_number, "key '" + key + "' given twice");
    entries[key] = {trim(content.substr(equals + 1)), line_number};
  }
  int format = 0;
  std::uint64_t body_count = 0;
  for (const auto& [key, entry] : header) {
    if (key == "format") {
      parse_value(entry, format, source, key);
    } else if (key == "body_count") {
      parse_value(entry, body_count, source, key);
    } else {
      fail_at(source, entry.line, "unknown key '" + key + "' before the first [body 0]");
    }
  }
  if (format != kBodyTableFormat)
    fail_at(source, 0,
            "format " + std::to_string(format) + " is not the format this build reads (" +
                std::to_string(kBodyTableFormat) + ")");
  if (body_count != sections.size()) {
    fail_at(source, header.count("body_count") ? header.at("body_count").line : 0,
            "body_count = " + std::to_string(body_count) + " but " +
                std::to_string(sections.size()) + " [body N] sections follow");
  }
  BodyTable table;
  table.bodies.resize(sections.size());
  for (std::size_t i = 0; i < sections.size(); ++i) {
    table.bodies[i].index = static_cast<std::uint32_t>(i);
    parse_body_section(sections[i], section_lines[i], source, table.bodies[i]);
  }
  return table;
}

void write_body_table(const std::string& path, const BodyTable& table) {
  write_file_atomically(path, format_body_table(table));
}

BodyTable read_body_table(const std::string& path) {
  return parse_body_table(read_whole_file(path), path);
}

}  // namespace scree::io
