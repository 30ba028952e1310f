// scree-validate-dem's scenes at their coarsest resolution (its --quick run, without writing
// files): every headline within its tolerance (buoyancy, left out of --quick, is run by
// `scree-validate-dem` in full and by tests/bodies/buoyancy_tests.cpp, label slow). Also the
// record and map JSON carry the schema's keys.
#include <catch2/catch.hpp>
#include <cstdio>

#include "dem_validation.hpp"

using namespace scree::dem_validation;

namespace {

void check_records(const std::vector<ResultRecord>& records, const char* name) {
  REQUIRE(records.size() == 1);
  std::printf("%s", record_table(records).c_str());
  for (const ResultRecord& record : records) {
    CHECK(record.case_name == name);
    CHECK(record.particles > 0);
    CHECK(record.wall_seconds > 0.0);
    const Metric& gate = record.gate_metric();
    INFO(record.case_name << " " << record.resolution << ": " << gate.name << " = " << gate.value
                          << " (tolerance " << gate.tolerance << ")");
    CHECK(gate.pass);
    CHECK(gate.value <= gate.tolerance);
    const std::string json = record_json(record);
    for (const char* key :
         {"\"case\"", "\"backend\": \"cpu\"", "\"resolution\"", "\"resolution_index\"", "\"dp\"",
          "\"particles\"", "\"steps\"", "\"wall_seconds\"", "\"status\"", "\"metrics\"",
          "\"error\"", "\"pass\""})
      CHECK(json.find(key) != std::string::npos);
  }
}

Options quick() {
  Options options;
  options.quick = true;
  return options;
}

}  // namespace

TEST_CASE("dem_restitution --quick: e within 2 % at 0.1-5 m/s", "[dem][validation]") {
  check_records(run_restitution(quick()), "dem_restitution");
}

TEST_CASE("dem_contact_time --quick: Hertz contact time within 2 %", "[dem][validation]") {
  check_records(run_contact_time(quick()), "dem_contact_time");
}

TEST_CASE("dem_incline --quick: g (sin - mu cos) within 1 %, no creep", "[dem][validation]") {
  check_records(run_incline(quick()), "dem_incline");
}

TEST_CASE("dem_oblique --quick: Chung & Ooi test 4 spin and e_t within 10 %", "[dem][validation]") {
  check_records(run_oblique(quick()), "dem_oblique");
}

TEST_CASE("buoyancy is left out of --quick", "[dem][validation]") {
  CHECK(run_buoyancy(quick()).empty());
}
