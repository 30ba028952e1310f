// The body table (bodies.txt): format and parse round trip, strict parsing, the case directory's
// check of particle counts per body; cases/obstacle_body builds (needs the geometry library) and
// runs 10 steps through scree-gencase and scree-solver.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gencase_test_support.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/body_table.hpp"
#include "solver/io/case_directory.hpp"

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
#include <Eigen/Core>

#include "geometry/mesh_export.hpp"
#include "geometry/primitive_meshes.hpp"
#endif

using namespace scree::gencase;
namespace fs = std::filesystem;

namespace {

scree::io::BodyRecord sample_body(std::uint32_t index) {
  scree::io::BodyRecord body;
  body.index = index;
  body.name = "rock" + std::to_string(index);
  body.material = "granite";
  body.density = 2650.5;
  body.fill = "shell";
  body.layers = 4;
  body.particle_count = 120;
  body.solid_point_count = 343;
  body.particles = {
      0.1 / 3.0, 2650.5 * 0.1 / 3.0, {1.0 / 3.0, -2e-9, 7.25}, {1, 2, 3, 2, 5, 6, 3, 6, 9}};
  body.mesh = {0.0333, 88.1, {0.33, 0.0, 7.2}, {1.1, 0.1, 0, 0.1, 5.5, 0, 0, 0, 9.9}};
  body.mesh_file = "scans/rock one.stl";
  body.mesh_units = "mm";
  body.scale = {1.5, 1.5, 2};
  body.rotate_degrees = {0, 30, -45};
  body.translate = {0.1, 0.2, 0.3};
  return body;
}

fs::path fresh_scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("scree_body_table_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("bodies.txt round-trips every field exactly", "[gencase][bodies]") {
  scree::io::BodyTable table;
  table.bodies = {sample_body(0), sample_body(1)};
  const std::string text = scree::io::format_body_table(table);
  CHECK(text.rfind("# scree body table, format 1", 0) == 0);
  const scree::io::BodyTable read = scree::io::parse_body_table(text, "bodies.txt");
  REQUIRE(read.bodies.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const scree::io::BodyRecord& a = table.bodies[i];
    const scree::io::BodyRecord& b = read.bodies[i];
    CHECK(b.index == i);
    CHECK(b.name == a.name);
    CHECK(b.material == a.material);
    CHECK(b.density == a.density);
    CHECK(b.fill == a.fill);
    CHECK(b.layers == a.layers);
    CHECK(b.particle_count == a.particle_count);
    CHECK(b.solid_point_count == a.solid_point_count);
    CHECK(b.particles.volume == a.particles.volume);
    CHECK(b.particles.mass == a.particles.mass);
    CHECK(b.particles.centre == a.particles.centre);
    CHECK(b.particles.inertia == a.particles.inertia);
    CHECK(b.mesh.mass == a.mesh.mass);
    CHECK(b.mesh.inertia == a.mesh.inertia);
    CHECK(b.mesh_file == a.mesh_file);
    CHECK(b.mesh_units == a.mesh_units);
    CHECK(b.scale == a.scale);
    CHECK(b.rotate_degrees == a.rotate_degrees);
    CHECK(b.translate == a.translate);
  }
}

TEST_CASE("bodies.txt is parsed strictly", "[gencase][bodies][errors]") {
  scree::io::BodyTable table;
  table.bodies = {sample_body(0)};
  const std::string text = scree::io::format_body_table(table);
  const auto fails_with = [](const std::string& bad, const std::string& says) {
    INFO(bad);
    CHECK_THROWS_WITH(scree::io::parse_body_table(bad, "case/bodies.txt"),
                      Catch::StartsWith("case/bodies.txt:") && Catch::Contains(says));
  };
  fails_with(replace_once(text, "density = 2650.5", "density = heavy"), "not a number");
  fails_with(replace_once(text, "density = 2650.5\n", ""), "has no 'density'");
  fails_with(replace_once(text, "fill = shell", "fill = foam"), "solid or shell");
  fails_with(replace_once(text, "[body 0]", "[body 1]"), "'[body 0]' was expected");
  fails_with(replace_once(text, "body_count = 1", "body_count = 2"), "1 [body N] sections follow");
  fails_with(replace_once(text, "layers = 4", "layers = 4\ncolour = red"), "unknown key 'colour'");
  fails_with(replace_once(text, "particles.centre = ", "particles.centre = 1 "), "3 numbers");
  fails_with(replace_once(text, "particle_count = 120", "particle_count = 400"),
             "exceeds solid_point_count");
  fails_with(replace_once(text, "format = 1", "format = 2"), "format 2");
}

TEST_CASE("the case directory checks bodies.txt against the body particles", "[gencase][bodies]") {
  // A box case, with two particles turned into body 0.
  testing::CaseXmlParts parts;
  parts.shapes = {R"(<box role="boundary" min="0 0 0" max="10 0 5" open="top" layers="2"/>)",
                  R"(<box role="fluid" min="0 0 0" max="4 0 3"/>)"};
  scree::gencase::GeneratedCase generated = testing::generate(parts);
  scree::io::CaseData data = generated.data;
  auto kinds = data.particles.get_field<std::uint32_t>("kind", 1);
  kinds[0] = kinds[1] = scree::make_particle_kind(scree::ParticleType::body, 0);
  for (scree::io::FrameField& field : data.particles.fields)
    if (field.name == "kind") std::memcpy(field.bytes.data(), kinds.data(), field.bytes.size());
  scree::io::BodyTable table;
  table.bodies = {sample_body(0)};
  table.bodies[0].particle_count = 2;
  data.bodies = table;

  const fs::path folder = fresh_scratch("directory");
  scree::io::write_case_directory(folder.string(), data);
  REQUIRE(fs::exists(folder / "bodies.txt"));
  const scree::io::CaseData read = scree::io::read_case_directory(folder.string());
  REQUIRE(read.bodies);
  CHECK(read.bodies->bodies[0].particle_count == 2);

  // A count that disagrees with particles.bin is an error naming the body.
  const std::string path = (folder / "bodies.txt").string();
  scree::io::write_file_atomically(path, replace_once(scree::io::read_whole_file(path),
                                                      "particle_count = 2", "particle_count = 3"));
  CHECK_THROWS_WITH(
      scree::io::read_case_directory(folder.string()),
      Catch::Contains("body 0 ('rock0') has particle_count 3") && Catch::Contains("holds 2"));
  // Body particles without a bodies.txt are an error too.
  fs::remove(path);
  CHECK_THROWS_WITH(scree::io::read_case_directory(folder.string()),
                    Catch::Contains("a particle of body 0"));
  // Rewriting the case without bodies removes a stale bodies.txt.
  scree::io::write_file_atomically(path, scree::io::format_body_table(table));
  scree::io::write_case_directory(folder.string(), generated.data);
  CHECK_FALSE(fs::exists(path));
  CHECK_FALSE(scree::io::read_case_directory(folder.string()).bodies);
  fs::remove_all(folder);
}

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)

TEST_CASE("cases/obstacle_body: an STL pier and an STL rock in a 3D dam break",
          "[gencase][cases][bodies]") {
  const std::string xml = std::string(SCREE_SOURCE_DIR) + "/cases/obstacle_body/case.xml";
  const CaseDescription description = read_case_xml(xml);
  REQUIRE(description.meshes.size() == 2);
  const GeneratedCase generated = build_case(description);
  const auto& s = generated.statistics;
  CHECK(s.fluid_count == 15 * 25 * 15);
  // The pier (hexagonal prism, circumradius 0.04 m, 0.12 m high): about its volume in particles.
  const double pier_volume = 1.5 * std::sqrt(3.0) * 0.04 * 0.04 * 0.12;
  CHECK(s.meshes[0].volume == Approx(pier_volume).epsilon(1e-6));
  CHECK(std::abs(double(s.particles_per_mesh[0]) - pier_volume / 1e-6) < 0.1 * pier_volume / 1e-6);
  CHECK(s.meshes[0].repairs == "none");
  CHECK(s.meshes[0].size_warning.empty());
  // The rock: millimetres, scaled 1.5, one body of kind body 0.
  REQUIRE(generated.data.bodies);
  const scree::io::BodyRecord& rock = generated.data.bodies->bodies.at(0);
  CHECK(rock.name == "rock");
  CHECK(rock.mesh_units == "mm");
  CHECK(rock.scale == std::array<double, 3>{1.5, 1.5, 1.5});
  CHECK(rock.particle_count == s.body_count);
  CHECK(rock.particle_count > 150);
  // At 6 particles across the rock's particle mass is within 3 % of the mesh's.
  CHECK(std::abs(rock.particles.mass - rock.mesh.mass) < 0.03 * rock.mesh.mass);
  CHECK(rock.mesh.centre[0] == Approx(0.21).margin(0.01));

  // Written and read back: the body table travels with the case directory.
  const fs::path folder = fresh_scratch("obstacle_body");
  scree::io::write_case_directory(folder.string(), generated.data);
  const scree::io::CaseData read = scree::io::read_case_directory(folder.string());
  REQUIRE(read.bodies);
  CHECK(read.bodies->bodies[0].particle_count == rock.particle_count);
  CHECK(read.parameters.boundary_count == s.boundary_count + s.body_count);
  fs::remove_all(folder);
}

TEST_CASE("cases/obstacle_body runs 10 steps: scree-gencase then scree-solver",
          "[gencase][cases][bodies][end-to-end]") {
  const fs::path scratch = fresh_scratch("end_to_end");
  const std::string xml = std::string(SCREE_SOURCE_DIR) + "/cases/obstacle_body/case.xml";
  const fs::path case_folder = scratch / "case", run_folder = scratch / "run";
  const auto run = [&](const std::string& command) {
    const fs::path log = scratch / "output.log";
    const int status = std::system((command + " > \"" + log.string() + "\" 2>&1").c_str());
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    INFO(command << "\n" << text.str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    return text.str();
  };
  const std::string summary = run(std::string("\"") + SCREE_GENCASE_EXECUTABLE + "\" \"" + xml +
                                  "\" \"" + case_folder.string() + "\"");
  CHECK(summary.find("body 0            'rock'") != std::string::npos);
  CHECK(summary.find("difference: mass") != std::string::npos);
  CHECK(summary.find("repairs: none") != std::string::npos);
  REQUIRE(fs::exists(case_folder / "bodies.txt"));
  const std::string solver_output =
      run(std::string("\"") + SCREE_SOLVER_EXECUTABLE + "\" \"" + case_folder.string() + "\" \"" +
          run_folder.string() + "\" --max-steps 10 --threads 2 --quiet");
  CHECK(fs::exists(run_folder / "run.json"));
  const std::string run_json = scree::io::read_whole_file((run_folder / "run.json").string());
  INFO(run_json);
  CHECK(run_json.find("\"steps\": 10") != std::string::npos);
  fs::remove_all(scratch);
}

TEST_CASE("scree-gencase --quiet still prints a mesh's size warning on stderr",
          "[gencase][cli][bodies]") {
  const fs::path scratch = fresh_scratch("size_warning");
  // A 35 mm pebble is 3.5 particles of dp = 0.01 across: too small to resolve well.
  const std::string rock = (scratch / "pebble.stl").string();
  scree::geometry::write_stl_ascii(
      rock, scree::geometry::make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(35, 35, 35)));
  testing::CaseXmlParts parts;
  parts.case_attributes = R"(name="warning" dimensions="3")";
  parts.geometry_attributes = R"(dp="0.01" domain_min="-0.1 -0.1 -0.1" domain_max="0.5 0.5 0.5")";
  parts.shapes = {R"(<box role="fluid" min="0.2 0.2 0.2" max="0.3 0.3 0.3"/>)",
                  "<mesh role=\"body\" file=\"" + rock +
                      "\" units=\"mm\" material=\"pine\" density=\"800\" "
                      "translate=\"0.05 0.05 0.05\"/>"};
  const fs::path xml = scratch / "warning.xml";
  std::ofstream(xml) << testing::make_case_xml(parts);
  const fs::path log = scratch / "stderr.log";
  const std::string command = std::string("\"") + SCREE_GENCASE_EXECUTABLE + "\" \"" +
                              xml.string() + "\" \"" + (scratch / "case").string() +
                              "\" --quiet 2> \"" + log.string() + "\"";
  const int status = std::system(command.c_str());
  const std::string errors = scree::io::read_whole_file(log.string());
  INFO(errors);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(errors.find("scree-gencase: warning: " + xml.string() + ":5: <mesh>: mesh '" + rock +
                    "'") != std::string::npos);
  CHECK(errors.find("check the units") != std::string::npos);
  fs::remove_all(scratch);
}

#endif  // SCREE_GENCASE_HAVE_GEOMETRY
