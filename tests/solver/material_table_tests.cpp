// The case directory's materials.txt: exact round trip and strict, physical checks.
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>

#include "solver/io/material_table.hpp"

using namespace scree::io;

namespace {

MaterialTable example_table() {
  MaterialTable table;
  table.wall_material = "concrete";
  table.materials.push_back({"granite", 5.0e10, 0.25, 0.8, 0.6, 0.7, 2650.0});
  table.materials.push_back({"concrete", 3.0e10, 0.2, 0.7, 0.55, 0.6, 2400.0});
  table.pairs.push_back({"granite", "concrete", 0.5, 0.5, 0.55});
  return table;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

void require_rejected(const std::string& text, const std::string& expected_words) {
  try {
    parse_material_table(text, "case/materials.txt");
    FAIL("accepted a broken table; expected: " << expected_words);
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.find("case/materials.txt:") != std::string::npos);
    CHECK(message.find(expected_words) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("material table round-trips exactly", "[io][materials]") {
  const MaterialTable table = example_table();
  const std::string text = format_material_table(table);
  const MaterialTable read = parse_material_table(text, "test");
  REQUIRE(read.materials.size() == 2);
  REQUIRE(read.pairs.size() == 1);
  CHECK(read.wall_material == "concrete");
  CHECK(read.materials[0].young_modulus == 5.0e10);
  CHECK(read.materials[1].poisson_ratio == 0.2);
  CHECK(read.pairs[0].static_friction == 0.55);
  CHECK(read.index_of("concrete") == 1);
  CHECK(read.find("steel") == nullptr);
  CHECK(format_material_table(read) == text);
}

TEST_CASE("material table rejects non-physical and inconsistent input", "[io][materials]") {
  const std::string text = format_material_table(example_table());
  require_rejected(replaced(text, "young_modulus = 50000000000", "young_modulus = -1"),
                   "young_modulus must be positive");
  require_rejected(replaced(text, "poisson_ratio = 0.25", "poisson_ratio = 0.5"),
                   "poisson_ratio must be in [0, 0.5)");
  require_rejected(replaced(text, "restitution = 0.80000000000000004", "restitution = 1.2"),
                   "restitution must be in (0, 1]");
  require_rejected(replaced(text, "static_friction = 0.69999999999999996", "static_friction = 0.1"),
                   "static_friction must be >= kinetic_friction");
  require_rejected(replaced(text, "wall_material = concrete", "wall_material = marble"),
                   "wall_material 'marble'");
  require_rejected(replaced(text, "a = granite", "a = basalt"), "material 'basalt'");
  require_rejected(replaced(text, "density = 2650", "colour = grey\ndensity = 2650"),
                   "unknown key 'colour'");
  require_rejected(replaced(text, "material_count = 2", "material_count = 3"),
                   "material_count = 3");
  require_rejected(replaced(text, "name = concrete", "name = granite"), "given twice");
  require_rejected(replaced(text, "[pair 0]", "[pair 1]"), "was expected");
}
