// cases/cubes_dambreak end to end at a coarse dp: gencase builds the flume with one cube and with
// a stack of three (STL bodies, the shipped materials), the solver runs the first 0.05 s with
// moving bodies and contacts, and body_poses.csv holds every cube at every output, resting on the
// floor (or on each other) before the wave arrives.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

void run_or_fail(const std::string& command) {
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
}

struct PoseRow {
  double time;
  int body;
  double x, y, z;
};

std::vector<PoseRow> read_poses(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  CHECK(line == "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz");
  std::vector<PoseRow> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    PoseRow row{};
    char comma;
    fields >> row.time >> comma >> row.body >> comma >> row.x >> comma >> row.y >> comma >> row.z;
    REQUIRE(fields);
    rows.push_back(row);
  }
  return rows;
}

void check_case(const std::string& xml, int cubes) {
  const fs::path work = fs::temp_directory_path() / ("scree_cubes_" + std::to_string(cubes));
  fs::remove_all(work);
  const std::string source = std::string(SCREE_SOURCE_DIR) + "/cases/cubes_dambreak/" + xml;
  run_or_fail(std::string(SCREE_GENCASE_EXECUTABLE) + " " + source + " " +
              (work / "case").string() + " --dp 0.04 --no-preview --quiet");
  run_or_fail(std::string(SCREE_SOLVER_EXECUTABLE) + " " + (work / "case").string() + " " +
              (work / "out").string() + " --time-max 0.05 --backend cpu --quiet");
  const std::vector<PoseRow> rows = read_poses(work / "out" / "body_poses.csv");
  REQUIRE(rows.size() % cubes == 0);
  REQUIRE(rows.size() / cubes >= 3);  // t = 0, outputs every 0.02 s, the end
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].body == static_cast<int>(i % cubes));
    const PoseRow& first = rows[i % cubes];
    // Front face 1.70 m from the gate at x = 1: the centre 0.075 m further; on the floor (and on
    // each other) the cubes move by far less than a particle before the wave arrives.
    CHECK(first.x == Approx(2.7 + 0.075).margin(0.04));
    CHECK(std::abs(rows[i].x - first.x) < 0.004);
    CHECK(std::abs(rows[i].z - first.z) < 0.004);
  }
  fs::remove_all(work);
}

}  // namespace

TEST_CASE("cubes_dambreak builds and runs with one cube and with a stack of three",
          "[bodies][case]") {
  check_case("case.xml", 1);
  check_case("stack.xml", 3);
}
