#include <catch2/catch.hpp>

#include "solver/physics/eos/tait.hpp"

TEST_CASE("Tait equation of state", "[eos]") {
  const float c0 = 20.0f;
  for (float gamma : {7.0f, 1.0f, 3.0f}) {
    const auto eos = scree::TaitEquationOfState::make(1000.0f, gamma, c0);
    INFO("gamma " << gamma);
    REQUIRE(eos.pressure(1000.0f) == Approx(0.0f).margin(1e-3));
    REQUIRE(eos.b_coefficient == Approx(c0 * c0 * 1000.0f / gamma));
    REQUIRE(eos.sound_speed(1000.0f) == Approx(c0));
    // dP/drho = c^2 (definition of the sound speed), checked by central differences.
    const float rho = 1010.0f;
    const double slope = (double(eos.pressure(rho + 0.05f)) - eos.pressure(rho - 0.05f)) / 0.1;
    REQUIRE(slope == Approx(double(eos.sound_speed(rho)) * eos.sound_speed(rho)).epsilon(2e-3));
    // The inverse returns the density.
    REQUIRE(eos.density_from_pressure(eos.pressure(1003.0f)) == Approx(1003.0f).epsilon(1e-5));
    REQUIRE(eos.pressure(990.0f) < 0.0f);
  }
}
