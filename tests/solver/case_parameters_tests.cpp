#include <catch2/catch.hpp>

#include "solver/backend/solver_settings.hpp"
#include "solver/io/case_parameters.hpp"
#include "test_particles.hpp"

TEST_CASE("case parameters round-trip exactly", "[parameters]") {
  scree::io::CaseParameters p = scree::testing::box_parameters(3, 0.3, 0.01, false);
  p.dp = 0.1 / 3.0;  // not representable in short decimal
  p.density_diffusion = "molteni";
  p.periodic = {true, false, true};
  const auto text = scree::io::format_case_parameters(p);
  const auto back = scree::io::parse_case_parameters(text, "test");
  REQUIRE(back.dp == p.dp);
  REQUIRE(back.density_diffusion == "molteni");
  REQUIRE(back.periodic[2]);
  REQUIRE(scree::io::format_case_parameters(back) == text);
}

TEST_CASE("bad case parameters are refused with the key named", "[parameters]") {
  const std::string good =
      scree::io::format_case_parameters(scree::testing::box_parameters(2, 0.3, 0.01, false));
  REQUIRE_THROWS_WITH(scree::io::parse_case_parameters(good + "Unknown = 3\n", "p.txt"),
                      Catch::Contains("unknown key 'Unknown'"));
  REQUIRE_THROWS_WITH(scree::io::parse_case_parameters(good + "CFLnumber = 2\n", "p.txt"),
                      Catch::Contains("given twice"));
  std::string negative = good;
  negative.replace(negative.find("\ndp = "), 6, "\ndp = -");
  REQUIRE_THROWS_WITH(scree::io::parse_case_parameters(negative, "p.txt"),
                      Catch::Contains("dp must be positive"));
  std::string nan = good;
  nan.replace(nan.find("Visco = "), 8, "Visco = nan");
  REQUIRE_THROWS_WITH(scree::io::parse_case_parameters(nan, "p.txt"), Catch::Contains("Visco"));
}

TEST_CASE("a periodic axis too short for the kernel is refused", "[parameters]") {
  scree::io::CaseParameters p = scree::testing::box_parameters(3, 0.05, 0.01, true);
  REQUIRE_THROWS_WITH(scree::make_solver_settings(p), Catch::Contains("periodic axis"));
}
