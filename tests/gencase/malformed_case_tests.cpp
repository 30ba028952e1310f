// Malformed or non-physical inputs: each is an error naming the file, the line and the element,
// and saying what is wrong.
#include <cmath>

#include "gencase_test_support.hpp"

using namespace scree::gencase;
using namespace scree::gencase::testing;

namespace {

// A valid case whose lines are: 1 <case>, 2 <constants>, 3 <geometry>, 4 boundary box,
// 5 fluid box, 6 </geometry>, 7 <execution>, 8 </case>.
CaseXmlParts valid_parts() {
  CaseXmlParts parts;
  parts.shapes = {R"(<box role="boundary" min="0 0 0" max="10 0 5" open="top" layers="2"/>)",
                  R"(<box role="fluid" min="0 0 0" max="4 0 3"/>)"};
  return parts;
}

struct ExpectedError {
  int line;
  std::string element;  // "" for errors of the file as a whole
  std::string says;     // a piece of the message
};

void check_error(const std::string& xml, const ExpectedError& expected) {
  INFO(xml);
  try {
    build_case(parse_case_xml(xml, "bad.xml"));
    FAIL("no error was raised");
  } catch (const GencaseError& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(error.location().file == "bad.xml");
    CHECK(error.location().line == expected.line);
    CHECK(message.find("bad.xml:" + std::to_string(expected.line) + ":") == 0);
    CHECK(error.location().element == expected.element);
    if (!expected.element.empty()) CHECK(message.find(expected.element) != std::string::npos);
    CHECK(message.find(expected.says) != std::string::npos);
  }
}

void check_error(const CaseXmlParts& parts, const ExpectedError& expected) {
  check_error(make_case_xml(parts), expected);
}

}  // namespace

TEST_CASE("the valid base case builds (so the errors below come from the one change)",
          "[gencase][errors]") {
  const GeneratedCase generated = generate(valid_parts());
  CHECK(generated.statistics.fluid_count == 12);
  CHECK(generated.statistics.boundary_count == 48);
}

TEST_CASE("malformed inputs name file, line and element", "[gencase][errors]") {
  SECTION("unknown element") {
    auto parts = valid_parts();
    parts.shapes[1] = R"(<sphere role="fluid" centre="0 0 0" radius="1"/>)";
    check_error(parts, {5, "<sphere>", "unknown element"});
  }
  SECTION("unknown element at case level") {
    auto parts = valid_parts();
    parts.constants = R"(<constant gravity="0 0 -9.81"/>)";
    check_error(parts, {2, "<constant>", "unknown element"});
  }
  SECTION("unknown attribute") {
    auto parts = valid_parts();
    parts.shapes[1] = R"(<box role="fluid" min="0 0 0" max="4 0 3" colour="blue"/>)";
    check_error(parts, {5, "<box>", "unknown attribute 'colour'"});
  }
  SECTION("unknown execution attribute") {
    auto parts = valid_parts();
    parts.execution = R"(<execution TimeMax="1" TimeOut="0.1" Viscosity="0.01"/>)";
    check_error(parts, {7, "<execution>", "unknown attribute 'Viscosity'"});
  }
  SECTION("malformed XML") {
    auto parts = valid_parts();
    parts.shapes[1] = R"(<box role="fluid" min="0 0 0" max="4 0 3">)";  // never closed
    const std::string xml = make_case_xml(parts);
    try {
      parse_case_xml(xml, "bad.xml");
      FAIL("no error");
    } catch (const GencaseError& error) {
      const std::string message = error.what();
      INFO(message);
      CHECK(message.find("bad.xml:") == 0);
      CHECK(error.location().line == 5);  // the unclosed element
      CHECK(message.find("bad.xml:5:") == 0);
      CHECK(message.find("malformed XML") != std::string::npos);
      CHECK(message.find("name=box") != std::string::npos);  // tinyxml2 names the element
    }
  }
  SECTION("missing quote") {
    auto parts = valid_parts();
    parts.shapes[0] = R"(<box role="boundary min="0 0 0" max="10 0 5"/>)";
    check_error(parts, {4, "", "malformed XML"});
  }
  SECTION("negative dp") {
    auto parts = valid_parts();
    parts.geometry_attributes = R"(dp="-0.01" domain_min="-10 0 -10" domain_max="20 0 20")";
    check_error(parts, {3, "<geometry>", "dp"});
  }
  SECTION("dp larger than the domain") {
    auto parts = valid_parts();
    parts.geometry_attributes = R"(dp="50" domain_min="-10 0 -10" domain_max="20 0 20")";
    check_error(parts, {3, "<geometry>", "larger than the domain"});
  }
  SECTION("min >= max") {
    auto parts = valid_parts();
    parts.shapes[1] = R"(<box role="fluid" min="4 0 0" max="0 0 3"/>)";
    check_error(parts, {5, "<box>", "min must be below max"});
  }
  SECTION("NaN") {
    auto parts = valid_parts();
    parts.constants = R"(<constants gravity="0 0 -9.81" rhop0="nan"/>)";
    check_error(parts, {2, "<constants>", "rhop0=\"nan\" is not a finite number"});
  }
  SECTION("a number with a unit glued on") {
    auto parts = valid_parts();
    parts.shapes[1] = R"(<box role="fluid" min="0 0 0" max="4m 0 3"/>)";
    check_error(parts, {5, "<box>", "three finite numbers"});
  }
  SECTION("bad role") {
    auto parts = valid_parts();
    parts.shapes[1] = R"(<box role="water" min="0 0 0" max="4 0 3"/>)";
    check_error(parts, {5, "<box>", "one of: fluid, boundary, void"});
  }
  SECTION("bad open face") {
    auto parts = valid_parts();
    parts.shapes[0] = R"(<box role="boundary" min="0 0 0" max="10 0 5" open="top,lid"/>)";
    check_error(parts, {4, "<box>", "'lid' is not a face"});
  }
  SECTION("front face in 2D") {
    auto parts = valid_parts();
    parts.shapes[0] = R"(<box role="boundary" min="0 0 0" max="10 0 5" open="front"/>)";
    check_error(parts, {4, "<box>", "no front or back face"});
  }
  SECTION("bad side") {
    auto parts = valid_parts();
    parts.shapes[0] = R"(<box role="boundary" min="0 0 0" max="10 0 5" side="outward"/>)";
    check_error(parts, {4, "<box>", "outside, inside"});
  }
  SECTION("layers below 1") {
    auto parts = valid_parts();
    parts.shapes[0] = R"(<box role="boundary" min="0 0 0" max="10 0 5" layers="0"/>)";
    check_error(parts, {4, "<box>", "at least 1"});
  }
  SECTION("fluid outside the domain") {
    auto parts = valid_parts();
    parts.shapes[1] = R"(<box role="fluid" min="0 0 0" max="30 0 3"/>)";
    check_error(parts, {5, "<box>", "outside the domain"});
  }
  SECTION("walls outside the domain") {
    auto parts = valid_parts();
    parts.geometry_attributes = R"(dp="1" domain_min="-1 0 -1" domain_max="20 0 20")";
    check_error(parts, {4, "<box>", "outside the domain"});
  }
  SECTION("2D gravity with a y component") {
    auto parts = valid_parts();
    parts.constants = R"(<constants gravity="0 -9.81 0"/>)";
    check_error(parts, {2, "<constants>", "zero y component"});
  }
  SECTION("missing required attribute") {
    auto parts = valid_parts();
    parts.geometry_attributes = R"(domain_min="-10 0 -10" domain_max="20 0 20")";
    check_error(parts, {3, "<geometry>", "required attribute 'dp' is missing"});
  }
  SECTION("no fluid") {
    auto parts = valid_parts();
    parts.shapes.pop_back();
    check_error(parts, {3, "<geometry>", "no fluid"});
  }
  SECTION("all fluid covered by walls") {
    auto parts = valid_parts();
    parts.shapes[0] =
        R"(<box role="boundary" min="0 0 0" max="4 0 3" side="inside" layers="all"/>)";
    check_error(parts, {3, "<geometry>", "no fluid"});
  }
  SECTION("attribute of another role") {
    auto parts = valid_parts();
    parts.shapes[0] = R"(<box role="boundary" min="0 0 0" max="10 0 5" hydrostatic="true"/>)";
    check_error(parts, {4, "<box>", "does not apply to a boundary box"});
  }
  SECTION("bad keyword value") {
    auto parts = valid_parts();
    parts.execution = R"(<execution TimeMax="1" TimeOut="0.1" Kernel="gaussian"/>)";
    check_error(parts, {7, "<execution>", "wendland, cubic"});
  }
  SECTION("non-physical execution value") {
    auto parts = valid_parts();
    parts.execution = R"(<execution TimeMax="1" TimeOut="0.1" RhopOutMax="900"/>)";
    check_error(parts, {7, "<execution>", "RhopOutMin < rhop0 < RhopOutMax"});
  }
  SECTION("section given twice") {
    auto parts = valid_parts();
    parts.constants += "<constants gamma=\"7\"/>";
    check_error(parts, {2, "<constants>", "given twice"});
  }
  SECTION("attribute given twice in another case") {
    auto parts = valid_parts();
    parts.constants = R"(<constants gamma="7" Gamma="7"/>)";
    check_error(parts, {2, "<constants>", "given twice"});
  }
  SECTION("missing execution") {
    auto parts = valid_parts();
    parts.execution = "";
    check_error(parts, {1, "<case>", "no <execution>"});
  }
  SECTION("bad dimensions") {
    auto parts = valid_parts();
    parts.case_attributes = R"(name="t" dimensions="4")";
    check_error(parts, {1, "<case>", "dimensions"});
  }
  SECTION("more particles than uint32 ids can number") {
    auto parts = valid_parts();
    parts.geometry_attributes = R"(dp="0.0001" domain_min="-10 0 -10" domain_max="20 0 20")";
    parts.shapes[1] = R"(<box role="fluid" min="0 0 0" max="19 0 19"/>)";
    check_error(parts, {5, "<box>", "more than 2^32"});
  }
  SECTION("mesh without the geometry library (or not wired yet)") {
    auto parts = valid_parts();
    parts.shapes.push_back(R"(<mesh role="boundary" file="scan.stl" units="mm"/>)");
    check_error(parts, {6, "<mesh>", "mesh"});
#if !defined(SCREE_GENCASE_HAVE_GEOMETRY)
    check_error(parts, {6, "<mesh>", "mesh support requires the geometry library"});
#endif
  }
}

TEST_CASE("an empty case file is an error naming the file", "[gencase][errors]") {
  CHECK_THROWS_WITH(parse_case_xml("  \n", "empty.xml"),
                    Catch::StartsWith("empty.xml: ") && Catch::Contains("empty"));
}

TEST_CASE("a missing case file is an error naming the file", "[gencase][errors]") {
  try {
    read_case_xml("/nonexistent/folder/no_such_case.xml");
    FAIL("no error");
  } catch (const GencaseError& error) {
    const std::string message = error.what();
    CHECK(message.find("/nonexistent/folder/no_such_case.xml") == 0);
    CHECK(message.find("no such file") != std::string::npos);
  }
}
