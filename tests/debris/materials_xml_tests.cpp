// The materials XML (gencase/materials_xml.hpp): the shipped library reads and holds the
// materials the issues name, each bad input is an error naming file, line and fix, and a case
// with bodies gets the materials it uses (and the walls') in its material table, body densities
// from the material when the mesh gives none.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "gencase/case_builder.hpp"
#include "gencase/case_xml_reader.hpp"
#include "gencase/materials_xml.hpp"

using namespace scree::gencase;

namespace {

// Parses `text` expecting a GencaseError at `line` containing `piece`.
void check_error(const std::string& text, int line, const std::string& piece) {
  INFO(text);
  try {
    parse_materials_xml(text, "lib.xml");
    FAIL("no error was raised");
  } catch (const GencaseError& error) {
    const std::string message = error.what();
    INFO(message);
    const std::string prefix = line > 0 ? "lib.xml:" + std::to_string(line) + ":" : "lib.xml: ";
    CHECK(message.rfind(prefix, 0) == 0);
    CHECK(message.find(piece) != std::string::npos);
  }
}

// A one-property library whose <property> is line 2 and values lines 3.. .
std::string library_with(const std::string& values) {
  return "<materials>\n<property name=\"rock\">\n" + values + "</property>\n</materials>\n";
}

const std::string kValid =
    "<Young_Modulus value=\"5e10\"/>\n<PoissonRatio value=\"0.25\"/>\n<Restt value=\"0.8\"/>\n"
    "<Kfric value=\"0.6\"/>\n<Density value=\"2650\"/>\n";

}  // namespace

TEST_CASE("the shipped materials library holds the named materials", "[materials]") {
  const MaterialLibrary library = read_materials_xml(shipped_materials_path());
  for (const char* name : {"steel", "aluminium", "lead", "pvc", "glass", "limestone", "granite",
                           "concrete", "hardwood", "softwood", "pine"}) {
    INFO(name);
    CHECK(library.table.find(name) != nullptr);
  }
  // The seed's validation table (DESIGN.md; reference/dem/hertz_normal_impact.md).
  const scree::io::MaterialRecord& steel = *library.table.find("steel");
  CHECK(steel.young_modulus == 200e9);
  CHECK(steel.poisson_ratio == 0.30);
  CHECK(steel.restitution == 0.85);
  CHECK(library.table.find("lead")->restitution == 0.40);
  CHECK(library.table.find("aluminium")->young_modulus == 65e9);
  // Sfric defaults to Kfric; granite gives its own.
  CHECK(steel.static_friction == steel.kinetic_friction);
  CHECK(library.table.find("granite")->static_friction >
        library.table.find("granite")->kinetic_friction);
}

TEST_CASE("a valid property reads every value", "[materials]") {
  const MaterialLibrary library =
      parse_materials_xml(library_with(kValid + "<Sfric value=\"0.7\"/>\n"), "lib.xml");
  REQUIRE(library.table.materials.size() == 1);
  const scree::io::MaterialRecord& rock = library.table.materials[0];
  CHECK(rock.name == "rock");
  CHECK(rock.young_modulus == 5e10);
  CHECK(rock.poisson_ratio == 0.25);
  CHECK(rock.restitution == 0.8);
  CHECK(rock.kinetic_friction == 0.6);
  CHECK(rock.static_friction == 0.7);
  CHECK(rock.density == 2650);
  CHECK(library.material_lines == std::vector<int>{2});
}

TEST_CASE("bad materials files are errors naming line and fix", "[materials]") {
  check_error("", 0, "empty");
  check_error("<materials>\n<property name=\"a\">\n", 2, "malformed XML");
  check_error("<stuff/>", 1, "root element must be <materials>");
  check_error("<materials>\n</materials>", 1, "no <property");
  check_error("<materials>\n<thing/>\n</materials>", 2, "unknown element inside <materials>");
  check_error(library_with(kValid + "<Colour value=\"1\"/>\n"), 8, "unknown element inside");
  check_error(library_with(kValid + "<Restt value=\"0.5\"/>\n"), 8, "given twice");
  check_error(library_with("<Young_Modulus value=\"5e10\"/>\n"), 2, "missing <PoissonRatio");
  check_error(library_with("<Young_Modulus value=\"-1\"/>\n"), 3, "must be positive");
  check_error(library_with("<Young_Modulus value=\"50\"/>\n"), 3, "pascals, not GPa");
  check_error(library_with("<Young_Modulus value=\"abc\"/>\n"), 3, "value");
  check_error(library_with("<Young_Modulus value=\"5e10\" unit=\"Pa\"/>\n"), 3,
              "unknown attribute");
  const std::string young = "<Young_Modulus value=\"5e10\"/>\n";
  check_error(library_with(young + "<PoissonRatio value=\"0.5\"/>\n"), 4, "[0, 0.5)");
  const std::string nu = young + "<PoissonRatio value=\"0.25\"/>\n";
  check_error(library_with(nu + "<Restt value=\"0\"/>\n"), 5, "(0, 1]");
  check_error(library_with(nu + "<Restt value=\"1.2\"/>\n"), 5, "(0, 1]");
  const std::string e = nu + "<Restt value=\"0.8\"/>\n";
  check_error(library_with(e + "<Kfric value=\"-0.1\"/>\n"), 6, "Kfric");
  check_error(library_with(e + "<Kfric value=\"0.6\"/>\n<Sfric value=\"0.5\"/>\n"), 7,
              "at least Kfric");
  check_error(library_with(e + "<Kfric value=\"0.6\"/>\n"), 2, "missing <Density");
  check_error(library_with(e + "<Kfric value=\"0.6\"/>\n<Density value=\"2.65\"/>\n"), 7,
              "unit mistake");
  // Names: unique, valid; pairs name defined materials once.
  const std::string property = "<property name=\"rock\">\n" + kValid + "</property>\n";
  check_error("<materials>\n" + property + property + "</materials>", 9, "already defined");
  check_error("<materials>\n<property name=\"a b\">\n" + kValid + "</property>\n</materials>", 2,
              "material name");
  check_error("<materials>\n" + property +
                  "<pair a=\"rock\" b=\"ice\">\n<Restt value=\"0.5\"/>\n<Kfric value=\"0.5\"/>\n"
                  "</pair>\n</materials>",
              9, "\"ice\" of the pair is not defined");
  const std::string pair =
      "<pair a=\"rock\" b=\"rock\">\n<Restt value=\"0.5\"/>\n<Kfric value=\"0.5\"/>\n</pair>\n";
  check_error("<materials>\n" + property + pair + pair + "</materials>", 13, "already given");
  check_error("<materials>\n" + property +
                  "<pair a=\"rock\" b=\"rock\">\n<Restt value=\"0.5\"/>\n</pair>\n</materials>",
              9, "missing <Kfric");
}

namespace {

// A 3D case with one body cube mesh; `materials` is the <materials> line (or empty) and `body`
// the extra attributes of the body mesh.
std::string body_case(const std::string& folder, const std::string& materials,
                      const std::string& body) {
  {
    std::ofstream cube(folder + "/cube.obj");
    cube << "v 0.2 0.2 0.2\nv 0.6 0.2 0.2\nv 0.6 0.6 0.2\nv 0.2 0.6 0.2\n"
            "v 0.2 0.2 0.6\nv 0.6 0.2 0.6\nv 0.6 0.6 0.6\nv 0.2 0.6 0.6\n"
            "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
            "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  }
  return "<case name=\"m\" dimensions=\"3\">\n" + materials +
         "\n<geometry dp=\"0.1\" domain_min=\"-1 -1 -1\" domain_max=\"2 2 2\">\n"
         "<box role=\"fluid\" min=\"1 0 0\" max=\"1.5 1 1\"/>\n"
         "<mesh role=\"body\" file=\"" +
         folder + "/cube.obj\" units=\"m\" " + body +
         "/>\n</geometry>\n<execution TimeMax=\"1\" TimeOut=\"0.1\"/>\n</case>\n";
}

}  // namespace

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
TEST_CASE("a case with bodies gets the materials it uses", "[materials]") {
  const std::string folder =
      (std::filesystem::temp_directory_path() / "scree_debris_materials_tests").string();
  std::filesystem::create_directories(folder);

  SECTION("the shipped library, concrete walls, density from the material") {
    const GeneratedCase generated =
        build_case(parse_case_xml(body_case(folder, "", "material=\"granite\""), "m.xml"));
    REQUIRE(generated.data.materials);
    const scree::io::MaterialTable& table = *generated.data.materials;
    CHECK(table.wall_material == "concrete");
    REQUIRE(table.materials.size() == 2);
    CHECK(table.materials[0].name == "granite");
    CHECK(table.materials[1].name == "concrete");
    REQUIRE(generated.data.bodies);
    CHECK(generated.data.bodies->bodies[0].density == 2650);
    // 4 x 4 x 4 lattice points of dp = 0.1 at the granite density.
    CHECK(generated.data.bodies->bodies[0].particles.mass == Approx(64 * 1e-3 * 2650));
  }
  SECTION("density= on the mesh wins over the material's") {
    const GeneratedCase generated = build_case(parse_case_xml(
        body_case(folder, "<materials walls=\"steel\"/>", "material=\"pine\" density=\"800\""),
        "m.xml"));
    CHECK(generated.data.bodies->bodies[0].density == 800);
    CHECK(generated.data.materials->wall_material == "steel");
  }
  SECTION("a case file's own library, its pairs among the materials used") {
    {
      std::ofstream library(folder + "/own.xml");
      library << "<materials>\n";
      for (const char* name : {"ice", "rock", "mud"}) {
        library << "<property name=\"" << name << "\">\n" << kValid << "</property>\n";
      }
      library << "<pair a=\"rock\" b=\"ice\"><Restt value=\"0.3\"/><Kfric value=\"0.2\"/></pair>\n"
                 "<pair a=\"mud\" b=\"mud\"><Restt value=\"0.1\"/><Kfric value=\"0.9\"/></pair>\n"
                 "</materials>\n";
    }
    const GeneratedCase generated = build_case(parse_case_xml(
        body_case(folder, "<materials file=\"own.xml\" walls=\"ice\"/>", "material=\"rock\""),
        folder + "/m.xml"));
    const scree::io::MaterialTable& table = *generated.data.materials;
    REQUIRE(table.materials.size() == 2);
    REQUIRE(table.pairs.size() == 1);
    CHECK(table.pairs[0].restitution == 0.3);
  }
  SECTION("an unknown body or wall material names the file and lists the names") {
    try {
      parse_case_xml(body_case(folder, "", "material=\"basalt\""), "m.xml");
      FAIL("no error");
    } catch (const GencaseError& error) {
      const std::string message = error.what();
      INFO(message);
      CHECK(message.rfind("m.xml:5: <mesh>:", 0) == 0);
      CHECK(message.find("\"basalt\"") != std::string::npos);
      CHECK(message.find("materials.xml") != std::string::npos);
      CHECK(message.find("granite, concrete") != std::string::npos);
    }
    try {
      parse_case_xml(body_case(folder, "<materials walls=\"marble\"/>", "material=\"granite\""),
                     "m.xml");
      FAIL("no error");
    } catch (const GencaseError& error) {
      const std::string message = error.what();
      INFO(message);
      CHECK(message.rfind("m.xml:2: <materials>:", 0) == 0);
      CHECK(message.find("\"marble\"") != std::string::npos);
    }
    CHECK_THROWS_WITH(
        parse_case_xml(body_case(folder, "<materials file=\"none.xml\"/>", "material=\"pine\""),
                       folder + "/m.xml"),
        Catch::Contains("cannot open the materials file"));
    CHECK_THROWS_WITH(parse_case_xml(body_case(folder, "<materials colour=\"red\"/>", ""), "m.xml"),
                      Catch::Contains("unknown attribute"));
  }
  SECTION("a case without bodies has no material table") {
    const std::string xml =
        "<case dimensions=\"3\">\n<geometry dp=\"0.1\" domain_min=\"0 0 0\" domain_max=\"1 1 1\">"
        "<box role=\"fluid\" min=\"0 0 0\" max=\"0.5 0.5 0.5\"/></geometry>\n"
        "<execution TimeMax=\"1\" TimeOut=\"0.1\"/>\n</case>\n";
    CHECK_FALSE(build_case(parse_case_xml(xml, "m.xml")).data.materials);
  }
  std::filesystem::remove_all(folder);
}
#endif
