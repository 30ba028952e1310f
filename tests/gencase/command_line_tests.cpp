// scree-gencase end to end: a good case writes a readable case directory; a bad one exits
// non-zero, says why on stderr and writes nothing.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gencase_test_support.hpp"
#include "solver/io/case_directory.hpp"

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string output;
};

RunResult run_gencase(const std::string& arguments, const fs::path& scratch) {
  const fs::path log = scratch / "output.log";
  const std::string command = std::string("\"") + SCREE_GENCASE_EXECUTABLE + "\" " + arguments +
                              " > \"" + log.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  return result;
}

fs::path fresh_scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("scree_gencase_cli_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

}  // namespace

TEST_CASE("scree-gencase writes the case directory and a summary", "[gencase][cli]") {
  const fs::path scratch = fresh_scratch("good");
  const fs::path output = scratch / "case";
  const std::string xml = std::string(SCREE_SOURCE_DIR) + "/cases/hydrostatic2d/case.xml";
  const RunResult run = run_gencase("\"" + xml + "\" \"" + output.string() + "\"", scratch);
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  CHECK(run.output.find("1152 fluid") != std::string::npos);
  CHECK(run.output.find("c0") != std::string::npos);
  const scree::io::CaseData data = scree::io::read_case_directory(output.string());
  CHECK(data.parameters.fluid_count == 1152);
  CHECK(data.particles.dimensions == 2);

  // --dp overrides the resolution.
  const RunResult coarse =
      run_gencase("\"" + xml + "\" \"" + output.string() + "\" --dp 0.025 --quiet", scratch);
  REQUIRE(coarse.exit_code == 0);
  CHECK(coarse.output.empty());
  CHECK(scree::io::read_case_directory(output.string()).parameters.fluid_count == 24 * 12);
  fs::remove_all(scratch);
}

TEST_CASE("scree-gencase on a bad case exits non-zero and writes nothing", "[gencase][cli]") {
  const fs::path scratch = fresh_scratch("bad");
  const fs::path xml = scratch / "bad.xml";
  scree::gencase::testing::CaseXmlParts parts;
  parts.shapes = {R"(<box role="boundary" min="0 0 0" max="10 0 5" open="top"/>)",
                  R"(<box role="fluid" min="0 0 0" max="40 0 3"/>)"};  // beyond the domain
  std::ofstream(xml) << scree::gencase::testing::make_case_xml(parts);
  const fs::path output = scratch / "case";
  const RunResult run =
      run_gencase("\"" + xml.string() + "\" \"" + output.string() + "\"", scratch);
  INFO(run.output);
  CHECK(run.exit_code == 1);
  CHECK(run.output.find("bad.xml:5: <box>") != std::string::npos);
  CHECK_FALSE(fs::exists(output));

  CHECK(run_gencase("", scratch).exit_code == 2);
  CHECK(run_gencase("a.xml", scratch).exit_code == 2);
  CHECK(run_gencase("\"" + xml.string() + "\" out --dp -1", scratch).exit_code == 2);
  fs::remove_all(scratch);
}

TEST_CASE("scree-gencase check needs the geometry library", "[gencase][cli]") {
  const fs::path scratch = fresh_scratch("check");
  const RunResult run = run_gencase("check missing.stl --units mm", scratch);
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  CHECK(run.exit_code != 0);  // the mesh does not exist
#else
  CHECK(run.exit_code == 1);
  CHECK(run.output.find("built without geometry support") != std::string::npos);
#endif
  CHECK(run_gencase("check missing.stl --units inches", scratch).exit_code == 2);
  fs::remove_all(scratch);
}
