// Fuzz targets: parameters.txt, bodies.txt and materials.txt, the key = value files of a case
// directory.
#include <stdexcept>
#include <string>

#include "fuzz_targets.hpp"
#include "solver/io/body_table.hpp"
#include "solver/io/case_parameters.hpp"
#include "solver/io/material_table.hpp"

namespace scree::fuzz {

int fuzz_case_parameters(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const io::CaseParameters parameters = io::parse_case_parameters(text, "fuzz/parameters.txt");
    io::validate_case_parameters(parameters, "fuzz/parameters.txt");
    // What parses must format and parse back to the same text (the exact round trip of
    // docs/formats.md).
    const std::string formatted = io::format_case_parameters(parameters);
    const std::string again =
        io::format_case_parameters(io::parse_case_parameters(formatted, "fuzz/formatted"));
    if (again != formatted) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

int fuzz_body_table(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const io::BodyTable table = io::parse_body_table(text, "fuzz/bodies.txt");
    const std::string formatted = io::format_body_table(table);
    const std::string again =
        io::format_body_table(io::parse_body_table(formatted, "fuzz/formatted"));
    if (again != formatted) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

int fuzz_material_table(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const io::MaterialTable table = io::parse_material_table(text, "fuzz/materials.txt");
    const std::string formatted = io::format_material_table(table);
    const std::string again =
        io::format_material_table(io::parse_material_table(formatted, "fuzz/formatted"));
    if (again != formatted) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace scree::fuzz
