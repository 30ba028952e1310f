// Shell bodies of lattice points (lattice_shell.hpp) and <debris fill="shell" layers="N">: the
// shell of a lattice cube has the closed-form count; a shell field places the same rocks as the
// solid one, each keeping its outer layers only, with the solid's mass properties, and the
// fluid stays out of the hollows.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gencase/lattice.hpp"
#include "gencase/lattice_shell.hpp"

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
#include "gencase/case_builder.hpp"
#include "gencase/case_xml_reader.hpp"
#include "solver/physics/particle_kind.hpp"
#endif

using namespace scree::gencase;

namespace {

std::vector<std::uint64_t> lattice_block(int nx, int ny, int nz) {
  std::vector<std::uint64_t> keys;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) keys.push_back(pack_lattice_key({i, j, k}));
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace

TEST_CASE("the shell of a lattice block keeps its outer layers", "[debris][shell]") {
  const std::vector<std::uint64_t> cube = lattice_block(10, 10, 10);
  // A point is kept when an outside point lies within `layers` spacings: for a block that is
  // the points within `layers` of a face.
  CHECK(lattice_shell(cube, 1, 3).size() == 1000 - 8 * 8 * 8);
  CHECK(lattice_shell(cube, 2, 3).size() == 1000 - 6 * 6 * 6);
  CHECK(lattice_shell(cube, 4, 3).size() == 1000 - 2 * 2 * 2);
  CHECK(lattice_shell(cube, 5, 3).size() == 1000);
  const std::vector<std::uint64_t> shell = lattice_shell(cube, 3, 3);
  CHECK(std::is_sorted(shell.begin(), shell.end()));
  for (const std::uint64_t key : shell) {
    const LatticeIndex index = unpack_lattice_key(key);
    int depth = 10;
    for (int axis = 0; axis < 3; ++axis)
      depth = std::min<int>(depth, std::min<int>(index[axis], 9 - index[axis]));
    CHECK(depth <= 2);  // layers 0, 1, 2 from the faces
  }
  // 2D (one y plane): only x-z neighbours count, so a square keeps its rim.
  const std::vector<std::uint64_t> square = lattice_block(10, 1, 10);
  CHECK(lattice_shell(square, 2, 2).size() == 100 - 6 * 6);
  CHECK(lattice_shell(square, 2, 3).size() == 100);  // in 3D the y faces are outside
}

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)

namespace {

// A 0.4 x 0.3 x 0.3 m tank (dp = 5 mm) filled with water to 0.2 m, with a Fuller field of
// 30-60 mm granite rocks in the water.
std::string submerged_field(const std::string& fill) {
  return "<case name=\"shell\" dimensions=\"3\">\n"
         "<geometry dp=\"0.005\" domain_min=\"-0.02 -0.02 -0.02\" domain_max=\"0.42 0.32 0.32\">\n"
         "<box role=\"boundary\" min=\"0 0 0\" max=\"0.4 0.3 0.3\" open=\"top\" layers=\"3\"/>\n"
         "<box role=\"fluid\" min=\"0 0 0\" max=\"0.4 0.3 0.2\"/>\n"
         "<debris curve=\"fuller\" d_min=\"0.03\" d_max=\"0.06\" sieves=\"4\" fraction=\"0.15\" "
         "region_min=\"0.05 0 0\" region_max=\"0.35 0.3 0.18\" material=\"granite\" seed=\"3\" " +
         fill + "/>\n</geometry>\n<execution TimeMax=\"1\" TimeOut=\"0.1\"/>\n</case>\n";
}

}  // namespace

TEST_CASE("debris fill=\"shell\": the same rocks, their outer layers, the solid's mass",
          "[debris][shell]") {
  const GeneratedCase solid = build_case(parse_case_xml(submerged_field(""), "solid.xml"));
  const GeneratedCase shell =
      build_case(parse_case_xml(submerged_field("fill=\"shell\" layers=\"2\""), "shell.xml"));
  REQUIRE(solid.data.bodies);
  REQUIRE(shell.data.bodies);
  const auto& solid_bodies = solid.data.bodies->bodies;
  const auto& shell_bodies = shell.data.bodies->bodies;
  REQUIRE(solid_bodies.size() >= 5);
  REQUIRE(shell_bodies.size() == solid_bodies.size());
  std::uint64_t solid_particles = 0, shell_particles = 0;
  for (std::size_t b = 0; b < solid_bodies.size(); ++b) {
    const auto& full = solid_bodies[b];
    const auto& hollow = shell_bodies[b];
    CHECK(full.fill == "solid");
    CHECK(hollow.fill == "shell");
    CHECK(hollow.layers == 2);
    CHECK(hollow.translate == full.translate);  // placement does not depend on the fill
    CHECK(hollow.solid_point_count == full.particle_count);
    CHECK(hollow.particle_count <= full.particle_count);
    CHECK(hollow.particle_count > 0);
    CHECK(hollow.particles.mass == full.particles.mass);
    CHECK(hollow.particles.inertia == full.particles.inertia);
    solid_particles += full.particle_count;
    shell_particles += hollow.particle_count;
  }
  CHECK(shell_particles < solid_particles);  // 30-60 mm rocks are 6-12 dp: most have a core
  CHECK(shell.statistics.body_count == shell_particles);
  // The hollows hold no fluid: the fluid is what the solid rocks leave.
  CHECK(shell.data.parameters.fluid_count == solid.data.parameters.fluid_count);
  CHECK(solid.data.parameters.fluid_count > 0);

  // The particles of each body in the frame are its record's count.
  std::vector<std::uint64_t> per_body(shell_bodies.size(), 0);
  const auto kinds = shell.data.particles.get_field<std::uint32_t>("kind", 1);
  for (const std::uint32_t kind : kinds)
    if (scree::particle_type(kind) == scree::ParticleType::body)
      ++per_body[scree::particle_body_index(kind)];
  for (std::size_t b = 0; b < shell_bodies.size(); ++b)
    CHECK(per_body[b] == shell_bodies[b].particle_count);
}

TEST_CASE("debris fill and layers errors name the fix", "[debris][shell][errors]") {
  const auto message = [](const std::string& fill) {
    try {
      parse_case_xml(submerged_field(fill), "bad.xml");
    } catch (const std::exception& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  CHECK(message("fill=\"shell\"").find("needs layers") != std::string::npos);
  CHECK(message("layers=\"2\"").find("only") != std::string::npos);
  CHECK(message("fill=\"shell\" layers=\"0\"").find("[1, 100]") != std::string::npos);
  CHECK(message("fill=\"hollow\"").find("fill") != std::string::npos);
}

#endif
