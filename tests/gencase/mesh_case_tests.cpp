// Meshes in the case XML (needs the geometry library): a cube mesh gives the particles of the
// equivalent box, units and placement are honoured, a void mesh cuts fluid, a body's particle
// mass properties match its mesh, overlaps and bad meshes are errors naming file and line;
// touching bodies build; 2D cases take meshes through their section by the plane y = 0.
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "gencase/case_summary.hpp"
#include "gencase_test_support.hpp"
#include "geometry/mesh_export.hpp"
#include "geometry/primitive_meshes.hpp"
#include "solver/io/case_directory.hpp"

using namespace scree::gencase;
using namespace scree::gencase::testing;
namespace fs = std::filesystem;

namespace {

fs::path scratch_folder() {
  const fs::path folder = fs::temp_directory_path() / "scree_gencase_mesh_tests";
  fs::create_directories(folder);
  return folder;
}

// Writes a mesh to the scratch folder; returns its absolute path.
std::string write_mesh(const std::string& name, const scree::geometry::Mesh& mesh) {
  const fs::path path = scratch_folder() / name;
  scree::geometry::write_stl_ascii(path.string(), mesh);
  return path.string();
}

scree::geometry::Mesh cube(double low, double high) {
  return scree::geometry::make_box(Eigen::Vector3d::Constant(low), Eigen::Vector3d::Constant(high));
}

// A cylinder of `radius` along the y axis (length 1, from y = -0.5 to 0.5) centred at
// (x, 0, z): its section by the plane of a 2D case is a disc.
scree::geometry::Mesh cylinder_along_y(double radius, double x, double z, int segments = 256) {
  scree::geometry::Mesh mesh = scree::geometry::make_cylinder(radius, 1.0, segments);
  for (Eigen::Vector3d& v : mesh.vertices) v = Eigen::Vector3d(x + v.x(), v.z(), z - v.y());
  return mesh;
}

// A 2D case of dp = 0.02 (x-z plane); the shapes start at line 4.
CaseXmlParts parts_2d(std::vector<std::string> shapes) {
  CaseXmlParts parts;
  parts.case_attributes = R"(name="mesh_test_2d" dimensions="2")";
  parts.geometry_attributes = R"(dp="0.02" domain_min="-0.2 0 -0.2" domain_max="1.2 0 1.2")";
  parts.shapes = std::move(shapes);
  return parts;
}

// A 3D case of dp = 0.1 in a domain that holds everything below; the shapes start at line 4.
CaseXmlParts parts_3d(std::vector<std::string> shapes) {
  CaseXmlParts parts;
  parts.case_attributes = R"(name="mesh_test" dimensions="3")";
  parts.geometry_attributes = R"(dp="0.1" domain_min="-1 -1 -1" domain_max="3 3 3")";
  parts.shapes = std::move(shapes);
  return parts;
}

void check_same_particles(const GeneratedCase& a, const GeneratedCase& b) {
  REQUIRE(a.data.particles.particle_count == b.data.particles.particle_count);
  CHECK(positions_of(a) == positions_of(b));
  CHECK(kinds_of(a) == kinds_of(b));
  CHECK(a.data.parameters.boundary_count == b.data.parameters.boundary_count);
  CHECK(a.data.parameters.fluid_count == b.data.parameters.fluid_count);
}

std::string mesh_element(const std::string& attributes) {
  return "<mesh " + attributes + "/>";
}

// Builds `parts` expecting a GencaseError at `line` whose message contains every piece.
void check_error(const CaseXmlParts& parts, int line, const std::vector<std::string>& pieces) {
  const std::string xml = make_case_xml(parts);
  INFO(xml);
  try {
    build_case(parse_case_xml(xml, "mesh_case.xml"));
    FAIL("no error was raised");
  } catch (const GencaseError& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.rfind("mesh_case.xml:" + std::to_string(line) + ": <mesh>: ", 0) == 0);
    for (const std::string& piece : pieces) CHECK(message.find(piece) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("a cube mesh boundary gives the particles of the equivalent box", "[gencase][mesh]") {
  const std::string file = write_mesh("cube.stl", cube(0.0, 1.0));
  const std::string fluid = R"(<box role="fluid" min="0.3 0.3 0.3" max="0.7 0.7 0.7"/>)";
  SECTION("side=outside: a closed tank, corners filled as a box's are") {
    for (const char* layers : {"1", "3"}) {
      const GeneratedCase box = generate(
          parts_3d({std::string(R"(<box role="boundary" min="0 0 0" max="1 1 1" layers=")") +
                        layers + "\"/>",
                    fluid}));
      const GeneratedCase mesh =
          generate(parts_3d({mesh_element("role=\"boundary\" file=\"" + file +
                                          "\" units=\"m\" layers=\"" + layers + "\""),
                             fluid}));
      check_same_particles(box, mesh);
    }
  }
  SECTION("side=inside: layers inside, or all") {
    const std::string outside_fluid = R"(<box role="fluid" min="1.5 0 0" max="2 1 1"/>)";
    for (const char* layers : {"2", "all"}) {
      const GeneratedCase box =
          generate(parts_3d({std::string(R"(<box role="boundary" min="0 0 0" max="1 1 1" )") +
                                 "side=\"inside\" layers=\"" + layers + "\"/>",
                             outside_fluid}));
      const GeneratedCase mesh = generate(
          parts_3d({mesh_element("role=\"boundary\" file=\"" + file +
                                 "\" units=\"m\" side=\"inside\" layers=\"" + layers + "\""),
                    outside_fluid}));
      check_same_particles(box, mesh);
    }
  }
  SECTION("placement: a centred unit cube translated by 0.5 and turned by 90 degrees") {
    const std::string centred = write_mesh("centred_cube.stl", cube(-0.5, 0.5));
    const GeneratedCase box =
        generate(parts_3d({R"(<box role="boundary" min="0 0 0" max="1 1 1" layers="2"/>)", fluid}));
    const GeneratedCase mesh = generate(parts_3d(
        {mesh_element("role=\"boundary\" file=\"" + centred +
                      R"(" units="m" layers="2" rotate_deg="90 0 90" translate="0.5 0.5 0.5")"),
         fluid}));
    check_same_particles(box, mesh);
    // scale="2 1 1" doubles the cube along x: [-1, 1] x [-0.5, 0.5]^2, then translated.
    const GeneratedCase long_box =
        generate(parts_3d({R"(<box role="boundary" min="0 0 0" max="2 1 1" layers="2"/>)", fluid}));
    const GeneratedCase scaled = generate(
        parts_3d({mesh_element("role=\"boundary\" file=\"" + centred +
                               R"(" units="m" layers="2" scale="2 1 1" translate="1 0.5 0.5")"),
                  fluid}));
    check_same_particles(long_box, scaled);
  }
}

TEST_CASE("mesh placement: scale, then rotation about x, then y, then z, then translation",
          "[gencase][mesh]") {
  // A centred box 0.8 x 0.6 x 0.4, as an obstacle (every point inside), against boxes.
  const std::string brick = write_mesh(
      "brick.stl",
      scree::geometry::make_box(Eigen::Vector3d(-0.4, -0.3, -0.2), Eigen::Vector3d(0.4, 0.3, 0.2)));
  const std::string water = R"(<box role="fluid" min="2 2 2" max="2.5 2.5 2.5"/>)";
  const auto obstacle = [&](const std::string& placement) {
    return generate(parts_3d({water, mesh_element("role=\"boundary\" file=\"" + brick +
                                                  "\" units=\"m\" side=\"inside\" "
                                                  "layers=\"all\" " +
                                                  placement)}));
  };
  const auto box = [&](const std::string& min, const std::string& max) {
    return generate(parts_3d({water, "<box role=\"boundary\" min=\"" + min + "\" max=\"" + max +
                                         "\" side=\"inside\" layers=\"all\"/>"}));
  };
  // x by 90: extents (0.8, 0.4, 0.6); then z by 90: (0.4, 0.8, 0.6). (z first, then x, would
  // give (0.6, 0.4, 0.8).)
  check_same_particles(obstacle(R"(rotate_deg="90 0 90" translate="1 1 1")"),
                       box("0.8 0.6 0.7", "1.2 1.4 1.3"));
  // Scale before rotation: (0.8, 1.2, 0.4), then z by 90: (1.2, 0.8, 0.4).
  check_same_particles(obstacle(R"(scale="1 2 1" rotate_deg="0 0 90" translate="1 1 1")"),
                       box("0.4 0.6 0.8", "1.6 1.4 1.2"));
  // y by 90 turns x into -z: (0.4, 0.6, 0.8).
  check_same_particles(obstacle(R"(rotate_deg="0 90 0" translate="1 1 1")"),
                       box("0.8 0.7 0.6", "1.2 1.3 1.4"));
}

TEST_CASE("walls outside a sphere: full thickness along the normal, nothing inside",
          "[gencase][mesh]") {
  const Eigen::Vector3d centre(1.02, 0.97, 1.01);
  const double radius = 0.6, dp = 0.1;
  const std::string sphere =
      write_mesh("tank_sphere.stl", scree::geometry::make_icosphere(radius, 4, centre));
  const GeneratedCase generated = generate(
      parts_3d({mesh_element("role=\"boundary\" file=\"" + sphere + "\" units=\"m\" layers=\"2\""),
                R"(<box role="fluid" min="0.8 0.8 0.8" max="1.2 1.2 1.2"/>)"}));
  const auto positions = positions_of(generated);
  const auto kinds = kinds_of(generated);
  std::set<std::array<long, 3>> walls;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (scree::particle_type(kinds[i]) != scree::ParticleType::boundary) continue;
    const Eigen::Vector3d p(positions[i][0], positions[i][1], positions[i][2]);
    const double distance = (p - centre).norm();
    // The icosphere's faces lie within 0.2 % of the radius inside the sphere.
    CHECK(distance > 0.997 * radius);                             // outside the surface
    CHECK(distance < radius + 2.0 * std::sqrt(3.0) * dp + 1e-9);  // within the cube layers
    walls.insert({std::lround(positions[i][0] / dp - 0.5), std::lround(positions[i][1] / dp - 0.5),
                  std::lround(positions[i][2] / dp - 0.5)});
  }
  // Every lattice point between the surface and 2 dp beyond it is a wall particle.
  std::size_t expected = 0;
  for (long x = 0; x < 25; ++x) {
    for (long y = 0; y < 25; ++y) {
      for (long z = 0; z < 25; ++z) {
        const Eigen::Vector3d p((x + 0.5) * dp, (y + 0.5) * dp, (z + 0.5) * dp);
        const double distance = (p - centre).norm();
        if (distance <= radius + 1e-3 || distance >= radius + 2.0 * dp - 1e-3) continue;
        ++expected;
        CHECK(walls.count({x, y, z}) == 1);
      }
    }
  }
  CHECK(expected > 500);
  CHECK(walls.size() > expected);  // plus the cube layers' corners
}

TEST_CASE("mesh units: a file in millimetres with units=\"mm\" is read in metres",
          "[gencase][mesh]") {
  const std::string millimetres = write_mesh("cube_mm.stl", cube(0.0, 1000.0));
  const std::string fluid = R"(<box role="fluid" min="0.3 0.3 0.3" max="0.7 0.7 0.7"/>)";
  const GeneratedCase box =
      generate(parts_3d({R"(<box role="boundary" min="0 0 0" max="1 1 1" layers="2"/>)", fluid}));
  const GeneratedCase mesh = generate(parts_3d(
      {mesh_element("role=\"boundary\" file=\"" + millimetres + "\" units=\"mm\" layers=\"2\""),
       fluid}));
  check_same_particles(box, mesh);
  // The same file in centimetres is ten times too large: it leaves the domain.
  check_error(parts_3d({mesh_element("role=\"boundary\" file=\"" + millimetres +
                                     "\" units=\"cm\" layers=\"2\""),
                        fluid}),
              4, {"outside the domain"});
}

TEST_CASE("a fluid mesh fills like a box; a void mesh cuts fluid only", "[gencase][mesh]") {
  const std::string file = write_mesh("fluid_cube.stl", cube(0.0, 1.0));
  const GeneratedCase box = generate(parts_3d({R"(<box role="fluid" min="0 0 0" max="1 1 1"/>)"}));
  const GeneratedCase mesh =
      generate(parts_3d({mesh_element("role=\"fluid\" file=\"" + file + "\" units=\"m\"")}));
  check_same_particles(box, mesh);

  // A sphere of radius 0.35 centred in the water removes exactly the fluid points inside it.
  const Eigen::Vector3d centre(0.52, 0.49, 0.5);
  const double radius = 0.35;
  const std::string sphere =
      write_mesh("void_sphere.stl", scree::geometry::make_icosphere(radius, 4, centre));
  const GeneratedCase cut = generate(parts_3d(
      {R"(<box role="boundary" min="0 0 0" max="1 1 1" open="top" layers="2"/>)",
       R"(<box role="fluid" min="0 0 0" max="1 1 1"/>)",
       mesh_element("role=\"void\" file=\"" + sphere + "\" units=\"m\""),
       // The void reaches into no wall here, but a void never removes walls: check with one.
       mesh_element("role=\"void\" file=\"" + sphere + "\" units=\"m\" translate=\"0 0 -0.4\"")}));
  const GeneratedCase uncut =
      generate(parts_3d({R"(<box role="boundary" min="0 0 0" max="1 1 1" open="top" layers="2"/>)",
                         R"(<box role="fluid" min="0 0 0" max="1 1 1"/>)"}));
  CHECK(cut.data.parameters.boundary_count == uncut.data.parameters.boundary_count);
  const auto positions = positions_of(cut);
  const auto kinds = kinds_of(cut);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!scree::is_fluid(kinds[i])) continue;
    const Eigen::Vector3d p(positions[i][0], positions[i][1], positions[i][2]);
    // The icosphere's flat faces lie within 0.2 % of the radius inside the sphere.
    if ((p - centre).norm() < 0.995 * radius ||
        (p - centre - Eigen::Vector3d(0, 0, -0.4)).norm() < 0.995 * radius)
      ++inside;
  }
  CHECK(inside == 0);
  const std::uint64_t removed = uncut.data.parameters.fluid_count - cut.data.parameters.fluid_count;
  CHECK(removed == cut.statistics.fluid_removed_by_void);
  CHECK(cut.statistics.particles_per_mesh[0] > 0);
  // The first sphere lies wholly in the water: it removes about its volume in particles.
  const double sphere_points = 4.0 / 3.0 * M_PI * std::pow(radius / 0.1, 3);
  CHECK(std::abs(double(cut.statistics.particles_per_mesh[0]) - sphere_points) <
        0.1 * sphere_points);
}

TEST_CASE("a body's particle mass properties match the mesh within 1 % at D/dp = 30",
          "[gencase][mesh][body]") {
  const double radius = 0.15, dp = 0.01, density = 2650;
  const Eigen::Vector3d centre(0.5031, 0.4987, 0.5102);  // off the lattice
  const std::string sphere =
      write_mesh("body_sphere.stl", scree::geometry::make_icosphere(radius, 4, centre));
  CaseXmlParts parts =
      parts_3d({R"(<box role="boundary" min="0.3 0.3 0.3" max="0.7 0.7 1" open="top" layers="2"/>)",
                R"(<box role="fluid" min="0.3 0.3 0.3" max="0.7 0.7 0.5"/>)",
                mesh_element("role=\"body\" name=\"ball\" file=\"" + sphere +
                             "\" units=\"m\" material=\"granite\" density=\"2650\"")});
  parts.geometry_attributes = R"(dp="0.01" domain_min="-0.1 -0.1 -0.1" domain_max="1.1 1.1 1.1")";
  const GeneratedCase generated = generate(parts);
  REQUIRE(generated.data.bodies);
  REQUIRE(generated.data.bodies->bodies.size() == 1);
  const scree::io::BodyRecord& body = generated.data.bodies->bodies[0];
  CHECK(body.name == "ball");
  CHECK(body.material == "granite");
  CHECK(body.density == density);
  CHECK(body.fill == "solid");
  CHECK(body.particle_count == body.solid_point_count);
  CHECK(body.mesh_file == sphere);

  // The particles of kind body 0 in the frame are the body's particles: their count, mass
  // and centre are the record's.
  const auto positions = positions_of(generated);
  const auto kinds = kinds_of(generated);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (scree::particle_type(kinds[i]) != scree::ParticleType::body) continue;
    CHECK(scree::particle_body_index(kinds[i]) == 0);
    sum += Eigen::Vector3d(positions[i][0], positions[i][1], positions[i][2]);
    ++count;
  }
  CHECK(count == body.particle_count);
  CHECK(generated.statistics.body_count == count);
  CHECK(generated.data.parameters.boundary_count ==
        generated.statistics.boundary_count + generated.statistics.body_count);
  CHECK(body.particles.mass == Approx(double(count) * density * dp * dp * dp).epsilon(1e-12));
  for (int axis = 0; axis < 3; ++axis)
    CHECK(body.particles.centre[axis] == Approx(sum[axis] / double(count)).epsilon(1e-12));

  // Particles against the continuous mesh: mass, centre (relative to the radius), inertia.
  CHECK(std::abs(body.particles.mass - body.mesh.mass) < 0.01 * body.mesh.mass);
  CHECK(std::abs(body.particles.volume - body.mesh.volume) < 0.01 * body.mesh.volume);
  for (int axis = 0; axis < 3; ++axis) {
    CHECK(std::abs(body.particles.centre[axis] - body.mesh.centre[axis]) < 0.01 * radius);
    CHECK(std::abs(body.mesh.centre[axis] - centre[axis]) < 1e-9);
  }
  const double moment = body.mesh.inertia[0];  // 2/5 M R^2 for the polyhedron's sphere
  CHECK(moment == Approx(0.4 * body.mesh.mass * radius * radius).epsilon(0.01));
  for (int entry = 0; entry < 9; ++entry)
    CHECK(std::abs(body.particles.inertia[entry] - body.mesh.inertia[entry]) < 0.01 * moment);

  // Bodies win over fluid: no fluid particle inside the ball.
  CHECK(generated.statistics.fluid_removed_by_body > 0);

  SECTION("fill=\"shell\": fewer particles, the mass properties of the full solid") {
    CaseXmlParts shell_parts = parts;
    shell_parts.shapes[2] = mesh_element("role=\"body\" name=\"ball\" file=\"" + sphere +
                                         "\" units=\"m\" material=\"granite\" density=\"2650\" "
                                         "fill=\"shell\" layers=\"4\"");
    const GeneratedCase shell = generate(shell_parts);
    const scree::io::BodyRecord& hollow = shell.data.bodies->bodies[0];
    CHECK(hollow.fill == "shell");
    CHECK(hollow.layers == 4);
    CHECK(hollow.solid_point_count == body.solid_point_count);
    CHECK(hollow.particle_count < body.particle_count);
    CHECK(hollow.particle_count > 0);
    CHECK(hollow.particles.mass == body.particles.mass);
    CHECK(hollow.particles.inertia == body.particles.inertia);
    CHECK(shell.statistics.body_count == hollow.particle_count);
    // The hollow holds no fluid either: the fluid is what the solid body leaves.
    CHECK(shell.data.parameters.fluid_count == generated.data.parameters.fluid_count);
    // Every shell particle lies within 4 dp of the surface (the icosphere's faces lie within
    // 0.2 % of the radius inside the sphere).
    const auto shell_positions = positions_of(shell);
    const auto shell_kinds = kinds_of(shell);
    for (std::size_t i = 0; i < shell_kinds.size(); ++i) {
      if (scree::particle_type(shell_kinds[i]) != scree::ParticleType::body) continue;
      const Eigen::Vector3d p(shell_positions[i][0], shell_positions[i][1], shell_positions[i][2]);
      CHECK((p - centre).norm() > radius - 4.0 * dp - 0.002 * radius);
    }
  }
}

TEST_CASE("mesh repairs and implausible sizes are reported", "[gencase][mesh]") {
  const std::string fluid = R"(<box role="fluid" min="0.3 0.3 0.3" max="0.7 0.7 0.7"/>)";
  scree::geometry::Mesh damaged = cube(0.0, 1.0);
  for (int i = 0; i < 4; ++i) std::swap(damaged.triangles[i][1], damaged.triangles[i][2]);
  damaged.triangles.push_back(damaged.triangles[5]);  // a duplicated face
  const std::string file = write_mesh("damaged_cube.stl", damaged);
  const CaseDescription description = parse_case_xml(
      make_case_xml(
          parts_3d({mesh_element("role=\"boundary\" file=\"" + file + "\" units=\"m\""), fluid})),
      "repaired.xml");
  const GeneratedCase repaired = build_case(description);
  REQUIRE(repaired.statistics.meshes.size() == 1);
  const std::string& repairs = repaired.statistics.meshes[0].repairs;
  INFO(repairs);
  CHECK(repairs.find("faces flipped") != std::string::npos);
  CHECK(repairs.find("duplicate faces removed") != std::string::npos);
  CHECK(repaired.statistics.meshes[0].triangles == 12);
  const GeneratedCase box =
      generate(parts_3d({R"(<box role="boundary" min="0 0 0" max="1 1 1"/>)", fluid}));
  check_same_particles(box, repaired);
  std::ostringstream summary;
  print_case_summary(summary, description, repaired);
  CHECK(summary.str().find("repairs: " + repairs) != std::string::npos);

  // A body 3.5 particles across: built, with a warning naming the mesh and its units.
  const std::string pebble = write_mesh("pebble.stl", cube(1.5, 1.85));
  const GeneratedCase small = generate(
      parts_3d({fluid, mesh_element("role=\"body\" file=\"" + pebble +
                                    "\" units=\"m\" material=\"granite\" density=\"2650\"")}));
  const std::string& warning = small.statistics.meshes[0].size_warning;
  CHECK(warning.find("pebble.stl") != std::string::npos);
  CHECK(warning.find("units m") != std::string::npos);
  CHECK(warning.find("check the units") != std::string::npos);
  // Moment-matched (moment_matching.hpp): the particle volume is the cube's 0.35³ m³ to within
  // one particle of dp³ (the plain inside points would be 4 x 4 x 4 = 64: the faces at 1.85
  // lie on lattice coordinates).
  CHECK(std::abs(double(small.data.bodies->bodies[0].particle_count) - 42.875) < 1.0);
}

TEST_CASE("bodies may not overlap walls or each other", "[gencase][mesh][body][errors]") {
  const std::string ball = write_mesh(
      "overlap_ball.stl", scree::geometry::make_icosphere(0.25, 3, Eigen::Vector3d(0.5, 0.5, 0.3)));
  const std::string body =
      "role=\"body\" file=\"" + ball + "\" units=\"m\" material=\"granite\" density=\"2650\"";
  const std::string tank = R"(<box role="boundary" min="0 0 0" max="2 1 1" open="top"/>)";
  const std::string water = R"(<box role="fluid" min="1.2 0 0" max="2 1 0.5"/>)";
  // Line 4 the tank, 5 the water, 6 the body sunk 0.15 m into the floor.
  check_error(parts_3d({tank, water, mesh_element(body + " translate=\"0 0 -0.2\"")}), 6,
              {"body 'overlap_ball'", "overlaps the boundary <box> at line 4", "move or shrink"});
  // A boundary mesh: the message names it and its file.
  const std::string pier = write_mesh(
      "overlap_pier.stl",
      scree::geometry::make_box(Eigen::Vector3d(0.6, 0.6, 0.1), Eigen::Vector3d(1.0, 1.0, 0.5)));
  check_error(parts_3d({tank, water,
                        mesh_element("role=\"boundary\" file=\"" + pier +
                                     "\" units=\"m\" side=\"inside\" layers=\"all\""),
                        mesh_element(body)}),
              7, {"overlaps the boundary <mesh> at line 6", "overlap_pier.stl"});
  // Two bodies.
  check_error(parts_3d({tank, water, mesh_element(body + " name=\"first\""),
                        mesh_element(body + " name=\"second\" translate=\"0.2 0 0\"")}),
              7, {"body 'second'", "overlaps the body <mesh> at line 6 ('first'"});
  // Apart, they are fine and numbered in file order.
  const GeneratedCase apart =
      generate(parts_3d({tank, water, mesh_element(body + " name=\"first\""),
                         mesh_element(body + " name=\"second\" translate=\"0.6 0 0\"")}));
  REQUIRE(apart.data.bodies->bodies.size() == 2);
  CHECK(apart.data.bodies->bodies[1].name == "second");
  CHECK(apart.data.bodies->bodies[1].index == 1);
  CHECK(apart.data.bodies->bodies[1].particles.centre[0] ==
        Approx(apart.data.bodies->bodies[0].particles.centre[0] + 0.6));
}

TEST_CASE("bad meshes are errors naming the case line and the mesh file",
          "[gencase][mesh][errors]") {
  const std::string water = R"(<box role="fluid" min="0 0 0" max="1 1 1"/>)";
  SECTION("missing file") {
    check_error(parts_3d({water, mesh_element(
                                     R"(role="boundary" file="/nonexistent/pier.stl" units="m")")}),
                5, {"/nonexistent/pier.stl", "cannot be opened"});
  }
  SECTION("a relative file is looked up beside the case XML") {
    const fs::path folder = scratch_folder() / "relative";
    fs::create_directories(folder);
    scree::geometry::write_stl_ascii((folder / "pier.stl").string(), cube(0.0, 1.0));
    const fs::path xml = folder / "case.xml";
    std::ofstream(xml) << make_case_xml(
        parts_3d({R"(<box role="fluid" min="1.5 0 0" max="2 1 1"/>)",
                  mesh_element(R"(role="boundary" file="pier.stl" units="m" side="inside")")}));
    const GeneratedCase generated = build_case(read_case_xml(xml.string()));
    CHECK(generated.statistics.particles_per_mesh[0] == 10 * 10 * 10 - 4 * 4 * 4);
  }
  SECTION("a point cloud (no faces)") {
    const fs::path cloud = scratch_folder() / "cloud.ply";
    std::ofstream(cloud) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    check_error(parts_3d({water, mesh_element("role=\"boundary\" file=\"" + cloud.string() +
                                              "\" units=\"m\"")}),
                5, {cloud.string(), "no triangles"});
  }
  SECTION("an open surface that cannot be repaired") {
    scree::geometry::Mesh open = cube(0.0, 1.0);
    open.triangles.resize(6);  // half the faces: an open surface, not a small hole
    const std::string file = write_mesh("open_surface.stl", open);
    check_error(parts_3d({water, mesh_element("role=\"boundary\" file=\"" + file +
                                              "\" units=\"m\" side=\"inside\"")}),
                5, {"open_surface.stl", "cannot be used"});
  }
}

TEST_CASE("mesh attributes are checked", "[gencase][mesh][errors]") {
  const std::string water = R"(<box role="fluid" min="0 0 0" max="1 1 1"/>)";
  const auto reader_error = [&](const std::string& attributes, const std::string& says) {
    check_error(parts_3d({water, mesh_element(attributes)}), 5, {says});
  };
  reader_error(R"(role="boundary" file="a.stl")", "'units' is missing");
  reader_error(R"(role="boundary" file="a.stl" units="inch")", "one of: m, cm, mm");
  reader_error(R"(file="a.stl" units="m")", "'role' is missing");
  reader_error(R"(role="body" file="a.stl" units="m" density="1000")", "'material' is missing");
  // density= is optional (the material's Density); an unknown material is refused by name.
  reader_error(R"(role="body" file="a.stl" units="m" material="unobtainium")",
               "material \"unobtainium\" is not in the materials file");
  reader_error(R"(role="body" file="a.stl" units="m" material="pvc" density="-1")",
               "density must be positive");
  reader_error(R"(role="body" file="a.stl" units="m" material="pvc" density="1" fill="shell")",
               "needs layers");
  reader_error(R"(role="fluid" file="a.stl" units="m" layers="2")", "does not apply");
  reader_error(R"(role="fluid" file="a.stl" units="m" material="pvc")", "does not apply");
  reader_error(R"(role="boundary" file="a.stl" units="m" layers="all")", "side=\"inside\"");
  reader_error(R"(role="boundary" file="a.stl" units="m" scale="0")", "positive number");
  reader_error(R"(role="boundary" file="a.stl" units="m" scale="1 2")", "positive number");
  reader_error(R"(role="boundary" file="a.stl" units="m" colour="red")", "unknown attribute");
}

TEST_CASE("touching bodies give up the points their moment matching took from each other",
          "[gencase][mesh][body]") {
  // Two 0.35 m cubes 1 mm apart, and a floor right under the lower one (dp = 0.1): each cube's
  // matching may take points up to dp/2 outside its surface, which the other cube or the floor
  // holds; the case builds without overlaps and each record is that of the points it keeps.
  const std::string lower =
      write_mesh("lower_cube.stl", scree::geometry::make_box(Eigen::Vector3d(0.52, 0.52, 0.0),
                                                             Eigen::Vector3d(0.87, 0.87, 0.35)));
  const std::string upper =
      write_mesh("upper_cube.stl", scree::geometry::make_box(Eigen::Vector3d(0.52, 0.52, 0.351),
                                                             Eigen::Vector3d(0.87, 0.87, 0.701)));
  const GeneratedCase generated =
      generate(parts_3d({R"(<box role="boundary" min="0 0 0" max="2 2 2" open="top" layers="2"/>)",
                         R"(<box role="fluid" min="0 0 0" max="0.4 2 0.5"/>)",
                         mesh_element("role=\"body\" name=\"lower\" file=\"" + lower +
                                      "\" units=\"m\" material=\"granite\" density=\"2650\""),
                         mesh_element("role=\"body\" name=\"upper\" file=\"" + upper +
                                      "\" units=\"m\" material=\"granite\" density=\"2650\"")}));
  REQUIRE(generated.data.bodies);
  REQUIRE(generated.data.bodies->bodies.size() == 2);
  const auto positions = positions_of(generated);
  const auto kinds = kinds_of(generated);
  std::array<std::uint64_t, 2> counts = {0, 0};
  std::array<Eigen::Vector3d, 2> sums = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::set<std::array<double, 3>> seen;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    REQUIRE(seen.insert({positions[i][0], positions[i][1], positions[i][2]}).second);
    if (scree::particle_type(kinds[i]) != scree::ParticleType::body) continue;
    const std::uint32_t b = scree::particle_body_index(kinds[i]);
    ++counts[b];
    sums[b] += Eigen::Vector3d(positions[i][0], positions[i][1], positions[i][2]);
  }
  for (int b = 0; b < 2; ++b) {
    const scree::io::BodyRecord& body = generated.data.bodies->bodies[b];
    CHECK(body.particle_count == counts[b]);
    CHECK(body.solid_point_count == counts[b]);
    CHECK(body.particles.mass == Approx(double(counts[b]) * 2650 * 0.001).epsilon(1e-12));
    for (int axis = 0; axis < 3; ++axis)
      CHECK(body.particles.centre[axis] == Approx(sums[b][axis] / double(counts[b])));
  }
}

TEST_CASE("2D cases: a box mesh gives the particles of the equivalent 2D box",
          "[gencase][mesh][2d]") {
  // The box spans y in [-0.5, 0.5]: its section by y = 0 is the rectangle [0, 1] x [0, 0.6].
  const std::string file = write_mesh(
      "box_2d.stl",
      scree::geometry::make_box(Eigen::Vector3d(0, -0.5, 0), Eigen::Vector3d(1, 0.5, 0.6)));
  const std::string fluid = R"(<box role="fluid" min="0.2 0 0.1" max="0.8 0 0.4"/>)";
  for (const char* layers : {"1", "3"}) {
    const GeneratedCase box = generate(
        parts_2d({std::string(R"(<box role="boundary" min="0 0 0" max="1 0 0.6" layers=")") +
                      layers + "\"/>",
                  fluid}));
    const GeneratedCase mesh =
        generate(parts_2d({mesh_element("role=\"boundary\" file=\"" + file +
                                        "\" units=\"m\" layers=\"" + layers + "\""),
                           fluid}));
    check_same_particles(box, mesh);
  }
  const GeneratedCase box_inside = generate(
      parts_2d({R"(<box role="boundary" min="0 0 0" max="1 0 0.6" side="inside" layers="2"/>)",
                R"(<box role="fluid" min="0.3 0 0.2" max="0.7 0 0.4"/>)"}));
  const GeneratedCase mesh_inside =
      generate(parts_2d({mesh_element("role=\"boundary\" file=\"" + file +
                                      "\" units=\"m\" side=\"inside\" layers=\"2\""),
                         R"(<box role="fluid" min="0.3 0 0.2" max="0.7 0 0.4"/>)"}));
  check_same_particles(box_inside, mesh_inside);
}

TEST_CASE("2D cases: a cylinder obstacle, a void and a body sliced by the x-z plane",
          "[gencase][mesh][2d][body]") {
  const double radius = 0.1, dp = 0.02;  // D/dp = 10 for the obstacle
  const std::string obstacle =
      write_mesh("obstacle_2d.stl", cylinder_along_y(radius, 0.5013, 0.2987));
  const std::string tank =
      R"(<box role="boundary" min="0 0 0" max="1 0 1" open="top" layers="2"/>)";
  const std::string water = R"(<box role="fluid" min="0 0 0" max="1 0 0.6"/>)";
  SECTION("a boundary obstacle: walls of the disc, no fluid inside it") {
    const GeneratedCase generated =
        generate(parts_2d({tank, water,
                           mesh_element("role=\"boundary\" file=\"" + obstacle +
                                        "\" units=\"m\" side=\"inside\" layers=\"2\"")}));
    CHECK(generated.data.parameters.dimensions == 2);
    CHECK(generated.statistics.particles_per_mesh[0] > 0);
    const auto positions = positions_of(generated);
    const auto kinds = kinds_of(generated);
    std::size_t walls_in_disc = 0;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      REQUIRE(positions[i][1] == 0.0);
      const double r = std::hypot(positions[i][0] - 0.5013, positions[i][2] - 0.2987);
      if (r < radius - 2.5 * dp)
        CHECK(scree::particle_type(kinds[i]) == scree::ParticleType::fluid);
      if (r < radius && scree::particle_type(kinds[i]) == scree::ParticleType::boundary)
        ++walls_in_disc;
      if (r < radius - 1e-4 && r > radius - 2.0 * dp + 1e-4)
        CHECK(scree::particle_type(kinds[i]) == scree::ParticleType::boundary);
    }
    CHECK(walls_in_disc == generated.statistics.particles_per_mesh[0]);
  }
  SECTION("a void: the disc holds no fluid") {
    const GeneratedCase generated = generate(parts_2d(
        {tank, water, mesh_element("role=\"void\" file=\"" + obstacle + "\" units=\"m\"")}));
    const auto positions = positions_of(generated);
    for (const auto& p : positions)
      CHECK(std::hypot(p[0] - 0.5013, p[2] - 0.2987) > radius - 0.5 * dp);
    // About the disc's area in lattice points.
    CHECK(std::abs(double(generated.statistics.fluid_removed_by_void) -
                   M_PI * radius * radius / (dp * dp)) < 0.1 * M_PI * radius * radius / (dp * dp));
  }
  SECTION("a body: mass properties per unit depth from the particles and the section") {
    const double body_radius = 0.2, density = 2650;  // D/dp = 20
    const std::string disc =
        write_mesh("body_2d.stl", cylinder_along_y(body_radius, 0.5031, 0.3987, 512));
    const GeneratedCase generated =
        generate(parts_2d({tank, water,
                           mesh_element("role=\"body\" name=\"disc\" file=\"" + disc +
                                        "\" units=\"m\" material=\"granite\" density=\"2650\"")}));
    REQUIRE(generated.data.bodies);
    const scree::io::BodyRecord& body = generated.data.bodies->bodies[0];
    CHECK(body.particle_count == body.solid_point_count);
    CHECK(body.particles.mass == Approx(double(body.particle_count) * density * dp * dp));
    const double area = M_PI * body_radius * body_radius;
    const double polar = 0.5 * density * area * body_radius * body_radius;  // about y
    CHECK(body.mesh.volume == Approx(area).epsilon(1e-4));
    CHECK(body.mesh.inertia[4] == Approx(polar).epsilon(1e-4));
    CHECK(std::abs(body.particles.volume / area - 1.0) < 0.01);
    CHECK(std::abs(body.particles.inertia[4] / polar - 1.0) < 0.01);
    CHECK(std::abs(body.particles.centre[0] - 0.5031) < 0.01 * body_radius);
    CHECK(body.particles.centre[1] == 0.0);
    CHECK(std::abs(body.particles.centre[2] - 0.3987) < 0.01 * body_radius);
    CHECK(generated.statistics.fluid_removed_by_body > 0);
  }
  SECTION("a mesh the plane misses is an error naming the line and the file") {
    const std::string above = write_mesh("above_2d.stl", [] {
      scree::geometry::Mesh mesh = cylinder_along_y(0.1, 0.5, 0.3);
      for (Eigen::Vector3d& v : mesh.vertices) v.y() += 2.0;
      return mesh;
    }());
    check_error(parts_2d({tank, water,
                          mesh_element("role=\"boundary\" file=\"" + above + "\" units=\"m\"")}),
                6, {"above_2d.stl", "does not cross the plane y = 0", "y range"});
  }
}

TEST_CASE("2D cases: a case with a mesh obstacle builds and runs end to end",
          "[gencase][mesh][2d][cli]") {
  // scree-gencase writes the case directory of a 2D dam break with a cylinder (axis along y)
  // as an obstacle; scree-solver runs 10 steps of it.
  const fs::path folder = scratch_folder() / "obstacle_2d_case";
  fs::remove_all(folder);
  fs::create_directories(folder);
  scree::geometry::write_stl_ascii((folder / "cylinder.stl").string(),
                                   cylinder_along_y(0.1, 0.6, 0.12, 128));
  {
    std::ofstream xml(folder / "case.xml");
    xml << R"(<case name="obstacle2d" dimensions="2">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <geometry dp="0.01" domain_min="-0.05 0 -0.05" domain_max="1.05 0 0.6">
    <box role="boundary" min="0 0 0" max="1 0 0.5" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="0.3 0 0.3" hydrostatic="true"/>
    <mesh role="boundary" file="cylinder.stl" units="m" side="inside" layers="3"/>
  </geometry>
  <execution TimeMax="0.02" TimeOut="0.01"/>
</case>
)";
  }
  const fs::path case_directory = folder / "case";
  const std::string gencase = std::string("\"") + SCREE_GENCASE_EXECUTABLE + "\" \"" +
                              (folder / "case.xml").string() + "\" \"" + case_directory.string() +
                              "\" --no-preview --quiet";
  INFO(gencase);
  REQUIRE(std::system(gencase.c_str()) == 0);
  const scree::io::CaseData data = scree::io::read_case_directory(case_directory.string());
  CHECK(data.particles.dimensions == 2);
  CHECK(data.parameters.fluid_count == 30 * 30);
  // The tank's walls alone, and the tank with the obstacle's walls: the obstacle adds its wall
  // layers (the points of the disc within 3 dp of its rim).
  CaseXmlParts tank_only =
      parts_2d({R"(<box role="boundary" min="0 0 0" max="1 0 0.5" open="top" layers="3"/>)",
                R"(<box role="fluid" min="0 0 0" max="0.3 0 0.3"/>)"});
  tank_only.geometry_attributes = R"(dp="0.01" domain_min="-0.05 0 -0.05" domain_max="1.05 0 0.6")";
  const std::uint64_t tank_walls = generate(tank_only).data.parameters.boundary_count;
  const double ring = M_PI * (0.1 * 0.1 - 0.07 * 0.07) / (0.01 * 0.01);
  CHECK(std::abs(double(data.parameters.boundary_count - tank_walls) - ring) < 0.1 * ring);
  const std::string solver = std::string("\"") + SCREE_SOLVER_EXECUTABLE + "\" \"" +
                             case_directory.string() + "\" \"" + (folder / "out").string() +
                             "\" --threads 1 --max-steps 10 --quiet";
  INFO(solver);
  CHECK(std::system(solver.c_str()) == 0);
  fs::remove_all(folder);
}

#endif  // SCREE_GENCASE_HAVE_GEOMETRY
