// Initial velocity and pressure fields of fluid boxes (gencase/initial_fields.hpp): expressions,
// the rotating square patch's series pressure, density from Tait inverted, and the errors.
#include <cmath>

#include "gencase/initial_fields.hpp"
#include "gencase_test_support.hpp"

using namespace scree::gencase;
using namespace scree::gencase::testing;

namespace {

// The Taylor-Green case of cases/taylor_green, small: a periodic unit square at dp = 0.1.
CaseXmlParts taylor_green_parts() {
  CaseXmlParts parts;
  parts.constants =
      R"~(<constants gravity="0 0 0" rhop0="1" gamma="7" speedsound="10" hdp="2" cflnumber="0.2"/>)~";
  parts.geometry_attributes = R"~(dp="0.1" domain_min="0 0 0" domain_max="1 0 1")~";
  parts.shapes = {R"~(<box role="fluid" min="0 0 0" max="1 0 1">)~",
                  R"~(<velocity x="-cos(2*pi*x)*sin(2*pi*z)" z="sin(2*pi*x)*cos(2*pi*z)"/>)~",
                  R"~(<pressure value="-0.25*rhop0*(cos(4*pi*x)+cos(4*pi*z))"/>)~", R"~(</box>)~"};
  parts.execution = R"~(<execution TimeMax="1" TimeOut="0.1" RhopOutMin="0.5" RhopOutMax="1.5"/>)~";
  return parts;
}

// Lines: 1 <case>, 2 <constants>, 3 <geometry>, 4 <box>, 5 first child, 6 second child, ...
void check_error(const CaseXmlParts& parts, int line, const std::string& element,
                 const std::string& says) {
  const std::string xml = make_case_xml(parts);
  INFO(xml);
  try {
    build_case(parse_case_xml(xml, "bad.xml"));
    FAIL("no error was raised");
  } catch (const GencaseError& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(error.location().line == line);
    CHECK(error.location().element == element);
    CHECK(message.find(says) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("the rotating square patch series has the published centre value", "[gencase][fields]") {
  // Le Touze et al. (2013), fluid_tests README: p(centre) = -0.1473 rho omega^2 L^2.
  CHECK(rotating_square_patch_pressure(0.5, 0.5, 1.0, 1.0, 1.0) == Approx(-0.147343).epsilon(1e-5));
  CHECK(rotating_square_patch_pressure(0.5, 0.5, 1.0, 1.0, 1.0) == Approx(-0.1473).epsilon(5e-4));
  // p scales with rho omega^2 L^2.
  CHECK(rotating_square_patch_pressure(1.0, 1.0, 2.0, 3.0, 5.0) ==
        Approx(-0.147343 * 5.0 * 9.0 * 4.0).epsilon(1e-5));
  // p = 0 on the free surface, symmetric about both mid-lines and the diagonal.
  CHECK(std::abs(rotating_square_patch_pressure(0.0, 0.3, 1.0, 1.0, 1.0)) < 1e-12);
  CHECK(std::abs(rotating_square_patch_pressure(0.3, 1.0, 1.0, 1.0, 1.0)) < 1e-9);
  CHECK(rotating_square_patch_pressure(0.2, 0.7, 1.0, 1.0, 1.0) ==
        Approx(rotating_square_patch_pressure(0.7, 0.2, 1.0, 1.0, 1.0)).epsilon(1e-12));
  CHECK(rotating_square_patch_pressure(0.2, 0.7, 1.0, 1.0, 1.0) ==
        Approx(rotating_square_patch_pressure(0.8, 0.7, 1.0, 1.0, 1.0)).epsilon(1e-12));
  // laplace(p) = 2 rho omega^2 (rigid rotation), by central differences at interior points; the
  // truncated series converges slowly in its second derivatives near the edges, hence 2 %.
  for (const auto& [x, z] : {std::pair{0.5, 0.5}, std::pair{0.3, 0.6}, std::pair{0.15, 0.8}}) {
    const double step = 1e-3;
    const auto p = [](double a, double b) {
      return rotating_square_patch_pressure(a, b, 1.0, 1.0, 1.0);
    };
    const double laplacian =
        (p(x + step, z) + p(x - step, z) + p(x, z + step) + p(x, z - step) - 4.0 * p(x, z)) /
        (step * step);
    INFO("x* " << x << " z* " << z);
    CHECK(laplacian == Approx(2.0).epsilon(0.02));
  }
}

TEST_CASE("a fluid box takes its velocity and pressure from expressions", "[gencase][fields]") {
  const GeneratedCase generated = generate(taylor_green_parts());
  const auto positions = positions_of(generated);
  REQUIRE(positions.size() == 100);
  const auto velocity = generated.data.particles.get_field<float>("velocity", 3);
  const auto density = generated.data.particles.get_field<float>("density", 1);
  const scree::io::CaseParameters& p = generated.data.parameters;
  REQUIRE(p.eos_b == Approx(100.0 / 7.0));
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double x = positions[i][0], z = positions[i][2];
    INFO("particle at x " << x << " z " << z);
    CHECK(velocity[3 * i] == Approx(-std::cos(2 * M_PI * x) * std::sin(2 * M_PI * z)).margin(1e-6));
    CHECK(velocity[3 * i + 1] == 0.0f);
    CHECK(velocity[3 * i + 2] ==
          Approx(std::sin(2 * M_PI * x) * std::cos(2 * M_PI * z)).margin(1e-6));
    const double pressure = -0.25 * (std::cos(4 * M_PI * x) + std::cos(4 * M_PI * z));
    // Tait inverted: rho = rhop0 (1 + p/B)^(1/gamma).
    CHECK(density[i] == Approx(std::pow(1.0 + pressure / p.eos_b, 1.0 / 7.0)).epsilon(1e-6));
    CHECK(tait_density(p, pressure) == Approx(density[i]).epsilon(1e-6));
  }
}

TEST_CASE("the rotating patch field sets the series pressure inside its square",
          "[gencase][fields]") {
  CaseXmlParts parts = taylor_green_parts();
  parts.geometry_attributes = R"~(dp="0.1" domain_min="-1 0 -1" domain_max="2 0 2")~";
  parts.shapes = {
      R"~(<box role="fluid" min="0 0 0" max="1 0 1">)~", R"~(<velocity x="z-0.5" z="-(x-0.5)"/>)~",
      R"~(<pressure field="rotating_square_patch" side="1" omega="1" centre_x="0.5" centre_z="0.5"/>)~",
      R"~(</box>)~"};
  const GeneratedCase generated = generate(parts);
  const auto positions = positions_of(generated);
  const auto velocity = generated.data.particles.get_field<float>("velocity", 3);
  const auto density = generated.data.particles.get_field<float>("density", 1);
  const scree::io::CaseParameters& p = generated.data.parameters;
  REQUIRE(positions.size() == 100);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double x = positions[i][0], z = positions[i][2];
    CHECK(velocity[3 * i] == Approx(z - 0.5).margin(1e-6));
    CHECK(velocity[3 * i + 2] == Approx(-(x - 0.5)).margin(1e-6));
    const double pressure = rotating_square_patch_pressure(x, z, 1.0, 1.0, 1.0);
    CHECK(pressure < 0.0);
    CHECK(density[i] == Approx(tait_density(p, pressure)).epsilon(1e-6));
    CHECK(density[i] < 1.0f);
  }
}

TEST_CASE("a point covered by two fluid boxes takes the first box's fields", "[gencase][fields]") {
  CaseXmlParts parts = taylor_green_parts();
  parts.shapes = {R"~(<box role="fluid" min="0 0 0" max="0.5 0 1"/>)~",
                  R"~(<box role="fluid" min="0 0 0" max="1 0 1">)~", R"~(<velocity x="2"/>)~",
                  R"~(<pressure value="0.5"/>)~", R"~(</box>)~"};
  const GeneratedCase generated = generate(parts);
  const auto positions = positions_of(generated);
  const auto velocity = generated.data.particles.get_field<float>("velocity", 3);
  const auto density = generated.data.particles.get_field<float>("density", 1);
  const double expected = tait_density(generated.data.parameters, 0.5);
  REQUIRE(positions.size() == 100);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const bool first_box = positions[i][0] < 0.5;
    CHECK(velocity[3 * i] == (first_box ? 0.0f : 2.0f));
    CHECK(density[i] == Approx(first_box ? 1.0 : expected).epsilon(1e-6));
  }
}

TEST_CASE("bad initial fields name file, line and element", "[gencase][fields][errors]") {
  SECTION("an unknown name in an expression") {
    auto parts = taylor_green_parts();
    parts.shapes[1] = R"~(<velocity x="U*cos(x)"/>)~";
    check_error(parts, 5, "<velocity>", "x=\"U*cos(x)\"");
  }
  SECTION("a syntax error in an expression") {
    auto parts = taylor_green_parts();
    parts.shapes[2] = R"~(<pressure value="1 +* x"/>)~";
    check_error(parts, 6, "<pressure>", "expression \"1 +* x\"");
  }
  SECTION("a y velocity in a 2D case") {
    auto parts = taylor_green_parts();
    parts.shapes[1] = R"~(<velocity x="1" y="1"/>)~";
    check_error(parts, 5, "<velocity>", "no y velocity");
  }
  SECTION("a velocity without components") {
    auto parts = taylor_green_parts();
    parts.shapes[1] = R"~(<velocity/>)~";
    check_error(parts, 5, "<velocity>", "gives no component");
  }
  SECTION("an unknown attribute") {
    auto parts = taylor_green_parts();
    parts.shapes[1] = R"~(<velocity x="1" w="1"/>)~";
    check_error(parts, 5, "<velocity>", "unknown attribute 'w'");
  }
  SECTION("pressure with both value and field") {
    auto parts = taylor_green_parts();
    parts.shapes[2] = R"~(<pressure value="1" field="rotating_square_patch"/>)~";
    check_error(parts, 6, "<pressure>", "exactly one of value=");
  }
  SECTION("an unknown named field") {
    auto parts = taylor_green_parts();
    parts.shapes[2] = R"~(<pressure field="dam_break"/>)~";
    check_error(parts, 6, "<pressure>", "rotating_square_patch");
  }
  SECTION("the rotating patch without its omega") {
    auto parts = taylor_green_parts();
    parts.shapes[2] =
        R"~(<pressure field="rotating_square_patch" side="1" centre_x="0.5" centre_z="0.5"/>)~";
    check_error(parts, 6, "<pressure>", "omega");
  }
  SECTION("a fluid box reaching outside the rotating patch's square") {
    auto parts = taylor_green_parts();
    parts.shapes[2] =
        R"~(<pressure field="rotating_square_patch" side="0.5" omega="1" centre_x="0.5" centre_z="0.5"/>)~";
    check_error(parts, 6, "<pressure>", "outside the rotating patch's square");
  }
  SECTION("an unknown child element") {
    auto parts = taylor_green_parts();
    parts.shapes[1] = R"~(<temperature value="20"/>)~";
    check_error(parts, 5, "<temperature>", "unknown element inside a fluid <box>");
  }
  SECTION("velocity given twice") {
    auto parts = taylor_green_parts();
    parts.shapes[2] = R"~(<velocity x="1"/>)~";
    check_error(parts, 6, "<velocity>", "given twice");
  }
  SECTION("a pressure field on a hydrostatic box") {
    auto parts = taylor_green_parts();
    parts.shapes[0] = R"~(<box role="fluid" min="0 0 0" max="1 0 1" hydrostatic="true">)~";
    check_error(parts, 6, "<pressure>", "hydrostatic");
  }
  SECTION("a pressure at or below -B has no density") {
    auto parts = taylor_green_parts();
    parts.shapes[2] = R"~(<pressure value="-20"/>)~";
    check_error(parts, 6, "<pressure>", "gives the density");
  }
  SECTION("a density outside RhopOutMin..RhopOutMax") {
    auto parts = taylor_green_parts();
    parts.shapes[2] = R"~(<pressure value="1e6"/>)~";
    check_error(parts, 6, "<pressure>", "RhopOutMin");
  }
  SECTION("a velocity that is not finite at a particle") {
    auto parts = taylor_green_parts();
    parts.shapes[1] = R"~(<velocity x="1/(x-0.05)"/>)~";
    check_error(parts, 5, "<velocity>", "must be finite");
  }
  SECTION("a boundary box with a velocity") {
    auto parts = taylor_green_parts();
    parts.shapes = {R"~(<box role="fluid" min="0 0 0" max="1 0 1"/>)~",
                    R"~(<box role="boundary" min="0 0 0" max="1 0 1" side="inside">)~",
                    R"~(<velocity x="1"/>)~", R"~(</box>)~"};
    check_error(parts, 6, "<velocity>", "unexpected element");
  }
}

TEST_CASE("cases/taylor_green and cases/rotating_patch build with their initial fields",
          "[gencase][fields][cases]") {
  ReadOptions options;
  options.dp_override = 0.04;
  {
    const GeneratedCase generated = build_case(
        read_case_xml(std::string(SCREE_SOURCE_DIR) + "/cases/taylor_green/case.xml", options));
    REQUIRE(generated.statistics.fluid_count == 625);
    CHECK(generated.data.parameters.periodic[0]);
    CHECK(generated.data.parameters.periodic[2]);
    // Mean of |v|^2 over the midpoint lattice: exactly U^2 / 2.
    const auto velocity = generated.data.particles.get_field<float>("velocity", 3);
    double sum = 0;
    for (std::size_t i = 0; i < 625; ++i)
      sum += velocity[3 * i] * velocity[3 * i] + velocity[3 * i + 2] * velocity[3 * i + 2];
    CHECK(sum / 625 == Approx(0.5).epsilon(1e-6));
  }
  {
    const GeneratedCase generated = build_case(
        read_case_xml(std::string(SCREE_SOURCE_DIR) + "/cases/rotating_patch/case.xml", options));
    REQUIRE(generated.statistics.fluid_count == 625);
    const scree::io::CaseParameters& p = generated.data.parameters;
    const auto positions = positions_of(generated);
    const auto density = generated.data.particles.get_field<float>("density", 1);
    // 25 points per side: one particle sits at the centre (0.5, 0.5).
    int centre = 0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      if (std::abs(positions[i][0] - 0.5) > 1e-9 || std::abs(positions[i][2] - 0.5) > 1e-9)
        continue;
      const double pressure = p.eos_b * (std::pow(density[i] / p.reference_density, p.gamma) - 1.0);
      CHECK(pressure == Approx(-0.147343).epsilon(1e-4));
      ++centre;
    }
    CHECK(centre == 1);
  }
}
