// `scree-gencase rock`: the written rock imports as a usable mesh in the asked units, the same
// seed writes the same bytes, bad command lines exit 2 (geometry builds only).
#include <catch2/catch.hpp>

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "gencase/rock_command.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh_scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("scree_gencase_rock_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

int run_rock(const std::vector<std::string>& arguments, std::string* error_text = nullptr) {
  std::ostringstream out, error;
  const int code = scree::gencase::run_rock_command(arguments, out, error);
  if (error_text) *error_text = error.str();
  return code;
}

std::string file_bytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("scree-gencase rock writes a usable rock in the asked units", "[gencase][rock]") {
  const fs::path scratch = fresh_scratch("units");
  const fs::path path = scratch / "rock.stl";
  // Through the executable: the dispatch in main.cpp.
  const std::string command = std::string("\"") + SCREE_GENCASE_EXECUTABLE + "\" rock \"" +
                              path.string() +
                              "\" --seed 11 --size 250 --elongation 0.6 --flatness 0.5 "
                              "--roughness 0.2 --units mm --quiet";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);

  scree::geometry::ImportOptions options;
  options.unit = "mm";
  const scree::geometry::ImportedMesh imported =
      scree::geometry::import_mesh(path.string(), options);
  const scree::geometry::RepairResult repaired =
      scree::geometry::check_and_repair_mesh(imported.mesh, "rock.stl");
  CHECK(repaired.report.usable);
  CHECK(repaired.report.faces_flipped == 0);
  // 250 mm along x, 150 mm along y, 75 mm along z (equivalent ellipsoid): the box is of
  // that order in metres.
  const Eigen::Vector3d extent = scree::geometry::bounding_box(imported.mesh).extent();
  CHECK(extent.x() == Approx(0.25).epsilon(0.15));
  CHECK(extent.y() == Approx(0.15).epsilon(0.15));
  CHECK(extent.z() == Approx(0.075).epsilon(0.15));
  fs::remove_all(scratch);
}

TEST_CASE("scree-gencase rock: same seed, same bytes; other seed, other bytes", "[gencase][rock]") {
  const fs::path scratch = fresh_scratch("seed");
  for (const char* extension : {".stl", ".obj", ".ply"}) {
    const fs::path first = scratch / (std::string("first") + extension);
    const fs::path second = scratch / (std::string("second") + extension);
    const fs::path other = scratch / (std::string("other") + extension);
    REQUIRE(run_rock({first.string(), "--seed", "3", "--quiet"}) == 0);
    REQUIRE(run_rock({second.string(), "--seed", "3", "--quiet"}) == 0);
    REQUIRE(run_rock({other.string(), "--seed", "4", "--quiet"}) == 0);
    CHECK(file_bytes(first) == file_bytes(second));
    CHECK(file_bytes(first) != file_bytes(other));
  }
  fs::remove_all(scratch);
}

TEST_CASE("scree-gencase rock refuses bad command lines", "[gencase][rock]") {
  const fs::path scratch = fresh_scratch("bad");
  const std::string path = (scratch / "rock.stl").string();
  std::string error;
  CHECK(run_rock({path}, &error) == 2);  // no seed
  CHECK(error.find("--seed") != std::string::npos);
  CHECK(run_rock({"--seed", "1"}) == 2);  // no file
  CHECK(run_rock({path, "--seed", "-1"}) == 2);
  CHECK(run_rock({path, "--seed", "x"}) == 2);
  CHECK(run_rock({path, "--seed", "1", "--roughness", "0.9"}, &error) == 2);
  CHECK(error.find("roughness") != std::string::npos);
  CHECK(run_rock({path, "--seed", "1", "--elongation", "1.5"}) == 2);
  CHECK(run_rock({path, "--seed", "1", "--size", "0"}) == 2);
  CHECK(run_rock({path, "--seed", "1", "--units", "inches"}) == 2);
  CHECK(run_rock({(scratch / "rock.vtk").string(), "--seed", "1"}) == 2);
  CHECK(run_rock({path, "--seed", "1", "--colour", "grey"}) == 2);
  CHECK_FALSE(fs::exists(path));
  CHECK(run_rock({(scratch / "missing" / "rock.stl").string(), "--seed", "1", "--quiet"}) == 1);
  fs::remove_all(scratch);
}
#endif
