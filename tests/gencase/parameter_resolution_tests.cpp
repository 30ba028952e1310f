// Resolved parameters (h, fluid height, c0, B, masses, counts) and the hydrostatic density.
#include <cmath>

#include "gencase/parameter_resolution.hpp"
#include "gencase_test_support.hpp"

using namespace scree::gencase;
using namespace scree::gencase::testing;

TEST_CASE("resolved parameters follow h = hdp dp, c0 = coefsound sqrt(g H), B = c0^2 rho0/gamma",
          "[gencase][parameters]") {
  CaseXmlParts parts;
  parts.geometry_attributes = "dp=\"0.01\" domain_min=\"-1 0 -1\" domain_max=\"1 0 1\"";
  parts.shapes = {R"(<box role="boundary" min="0 0 0" max="0.5 0 0.5" open="top"/>)",
                  R"(<box role="fluid" min="0 0 0" max="0.2 0 0.3"/>)"};
  SECTION("2D, measured fluid height") {
    const auto p = generate(parts).data.parameters;
    CHECK(p.dimensions == 2);
    CHECK(p.smoothing_length == Approx(0.02));
    CHECK(p.fluid_height == Approx(0.3));  // 30 rows of dp = 0.01
    const double c0 = 20 * std::sqrt(9.81 * 0.3);
    CHECK(p.speed_of_sound == Approx(c0));
    CHECK(p.eos_b == Approx(c0 * c0 * 1000 / 7));
    CHECK(p.fluid_particle_mass == Approx(1000 * 0.01 * 0.01));
    CHECK(p.boundary_particle_mass == Approx(1000 * 0.01 * 0.01));
    CHECK(p.fluid_count == 20 * 30);
    CHECK(p.boundary_count == 56 * 53 - 50 * 50);
    CHECK(estimated_time_step(p) == Approx(0.2 * 0.02 / c0));
  }
  SECTION("speedsound and hswl override, coefh gives hdp") {
    parts.constants =
        R"(<constants gravity="0 0 -9.81" rhop0="997" gamma="7" speedsound="30" coefh="1.2" hswl="0.5"/>)";
    const auto p = generate(parts).data.parameters;
    CHECK(p.speed_of_sound == Approx(30));
    CHECK(p.fluid_height == Approx(0.5));
    CHECK(p.hdp == Approx(1.2 * std::sqrt(2.0)));
    CHECK(p.smoothing_length == Approx(1.2 * std::sqrt(2.0 * 0.01 * 0.01)));
    CHECK(p.eos_b == Approx(30.0 * 30.0 * 997 / 7));
    CHECK(p.fluid_particle_mass == Approx(997 * 1e-4));
  }
  SECTION("3D masses are rho0 dp^3") {
    parts.case_attributes = "name=\"t\" dimensions=\"3\"";
    parts.geometry_attributes = "dp=\"0.02\" domain_min=\"-1 -1 -1\" domain_max=\"1 1 1\"";
    parts.shapes = {R"(<box role="fluid" min="0 0 0" max="0.2 0.1 0.3"/>)"};
    const auto p = generate(parts).data.parameters;
    CHECK(p.fluid_particle_mass == Approx(1000 * 0.02 * 0.02 * 0.02));
    CHECK(p.fluid_count == 10 * 5 * 15);
    CHECK(p.boundary_count == 0);
  }
  SECTION("every execution attribute reaches the parameters") {
    parts.execution =
        R"(<execution StepAlgorithm="Verlet" Kernel="cubic" ViscoTreatment="laminar" Visco="1e-6"
                   ViscoBoundFactor="2" DensityDT="molteni" DensityDTvalue="0.2" TimeMax="3"
                   TimeOut="0.05" DtIni="1e-5" DtMin="1e-8" RhopOutMin="600" RhopOutMax="1400"
                   GravityRampTime="0.25" MaxLostFraction="0.1" VerletSteps="50" CellDivisions="1"
                   DtMinMaxSteps="7"/>)";
    const auto p = generate(parts).data.parameters;
    CHECK(p.step_algorithm == "verlet");
    CHECK(p.kernel == "cubic");
    CHECK(p.viscosity_treatment == "laminar");
    CHECK(p.viscosity == Approx(1e-6));
    CHECK(p.viscosity_boundary_factor == Approx(2));
    CHECK(p.density_diffusion == "molteni");
    CHECK(p.density_diffusion_value == Approx(0.2));
    CHECK(p.time_max == Approx(3));
    CHECK(p.time_out == Approx(0.05));
    CHECK(p.dt_initial == Approx(1e-5));
    CHECK(p.dt_min == Approx(1e-8));
    CHECK(p.rhop_out_min == Approx(600));
    CHECK(p.rhop_out_max == Approx(1400));
    CHECK(p.gravity_ramp_time == Approx(0.25));
    CHECK(p.max_lost_fraction == Approx(0.1));
    CHECK(p.verlet_steps == 50);
    CHECK(p.cell_divisions == 1);
    CHECK(p.dt_min_max_steps == 7);
  }
  SECTION("periodic axes and case-insensitive attribute names") {
    parts.constants = R"(<constants Gravity="0 0 -9.81" RHOP0="1000" CFLnumber="0.3"/>)";
    parts.shapes.push_back(R"(<!-- a comment is fine -->)");
    const std::string xml = make_case_xml(parts);
    const auto with_periodic = xml.substr(0, xml.find("<execution")) +
                               "<periodic x=\"true\" z=\"false\"/>\n" +
                               xml.substr(xml.find("<execution"));
    const auto p = generate(with_periodic).data.parameters;
    CHECK(p.cfl_number == Approx(0.3));
    CHECK(p.periodic == std::array<bool, 3>{true, false, false});
  }
}

TEST_CASE("hydrostatic density: rho = rho0 (1 + rho0 |g| (z_top - z) / B)^(1/gamma)",
          "[gencase][parameters]") {
  CaseXmlParts parts;
  parts.geometry_attributes = "dp=\"0.01\" domain_min=\"-1 0 -1\" domain_max=\"1 0 1\"";
  parts.shapes = {R"(<box role="boundary" min="0 0 0" max="0.3 0 0.4" open="top"/>)",
                  R"(<box role="fluid" min="0 0 0" max="0.1 0 0.3" hydrostatic="true"/>)",
                  R"(<box role="fluid" min="0.1 0 0" max="0.3 0 0.2"/>)"};
  const GeneratedCase generated = generate(parts);
  const auto& p = generated.data.parameters;
  const auto positions = positions_of(generated);
  const auto kinds = kinds_of(generated);
  const auto densities = generated.data.particles.get_field<float>("density", 1);
  int hydrostatic_count = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!scree::is_fluid(kinds[i]) || positions[i][0] > 0.1) {
      CHECK(densities[i] == 1000.0f);  // walls and the second (non-hydrostatic) box
      continue;
    }
    ++hydrostatic_count;
    const double pressure = 1000 * 9.81 * (0.3 - positions[i][2]);
    const double expected = 1000 * std::pow(1 + pressure / p.eos_b, 1.0 / 7.0);
    CHECK(densities[i] == Approx(expected).epsilon(1e-6));
    // Tait forwards gives back the hydrostatic pressure.
    const double tait = p.eos_b * (std::pow(densities[i] / 1000.0, 7.0) - 1);
    CHECK(tait == Approx(pressure).margin(0.5));  // float density
    CHECK(densities[i] > 1000.0f);
  }
  CHECK(hydrostatic_count == 10 * 30);
  CHECK(hydrostatic_density(p, 0.0) == Approx(1000.0));
}
