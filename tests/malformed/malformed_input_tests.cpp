// The malformed-input suite: every row of expectations.txt runs a real tool (scree-gencase,
// scree-solver, scree-postproc) on a broken input from inputs/ and checks that it ends with the
// expected exit code and one line naming the file and what to change, without a crash, a hang
// or output that could pass for complete (docs/reliability.md).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "solver/io/case_directory.hpp"
#include "tool_run.hpp"

namespace {

namespace fs = std::filesystem;

struct Expectation {
  std::string name;
  std::string setup;
  std::vector<std::string> command;
  int exit_code = 0;
  std::string message;
  std::string file;
};

std::string trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

std::string substitute(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    text.replace(at, key.size(), value);
    at += value.size();
  }
  return text;
}

std::vector<Expectation> read_expectations(const fs::path& work_root) {
  const fs::path table = fs::path(SCREE_MALFORMED_DIRECTORY) / "expectations.txt";
  std::ifstream in(table);
  REQUIRE(in.good());
  std::vector<Expectation> rows;
  for (std::string line; std::getline(in, line);) {
    if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
    std::vector<std::string> columns;
    for (std::size_t start = 0;;) {
      const std::size_t bar = line.find(" | ", start);
      columns.push_back(trimmed(line.substr(start, bar - start)));
      if (bar == std::string::npos) break;
      start = bar + 3;
    }
    INFO(table.string() << ": " << line);
    REQUIRE(columns.size() == 6);
    Expectation row;
    row.name = columns[0];
    row.setup = columns[1];
    const std::string inputs = (fs::path(SCREE_MALFORMED_DIRECTORY) / "inputs").string();
    const std::string work = (work_root / row.name).string();
    std::istringstream words(
        substitute(substitute(columns[2], "{inputs}", inputs), "{work}", work));
    for (std::string word; words >> word;) row.command.push_back(word);
    row.exit_code = std::stoi(columns[3]);
    row.message = columns[4];
    row.file = columns[5];
    rows.push_back(row);
  }
  return rows;
}

std::string executable_of(const std::string& tool) {
  if (tool == "gencase") return SCREE_GENCASE_EXECUTABLE;
  if (tool == "solver") return SCREE_SOLVER_EXECUTABLE;
  if (tool == "postproc") return SCREE_POSTPROC_EXECUTABLE;
  FAIL("unknown tool '" << tool << "' in expectations.txt");
  return "";
}

// True when some line of `output` holds both substrings.
bool line_with_both(const std::string& output, const std::string& first,
                    const std::string& second) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);)
    if (line.find(first) != std::string::npos && line.find(second) != std::string::npos)
      return true;
  return false;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// What a failed run may not leave behind in its work folder.
void check_no_output_passed_off_as_complete(const fs::path& work, const Expectation& row) {
  for (const auto& entry : fs::recursive_directory_iterator(work)) {
    INFO("left behind: " << entry.path().string());
    CHECK(entry.path().extension() != ".tmp");  // a half-written file of an atomic write
  }
  const fs::path case_directory = work / "case";
  if (row.exit_code != 0 && fs::exists(case_directory)) {
    INFO("a failed scree-gencase left " << case_directory.string());
    CHECK_THROWS(scree::io::read_case_directory(case_directory.string()));
  }
  const fs::path summary = work / "out" / "run.json";
  if (row.exit_code != 0 && fs::exists(summary)) {
    CHECK(read_text(summary).find("\"status\": \"finished\"") == std::string::npos);
  }
  const fs::path collection = work / "out" / "vtk" / "particles.pvd";
  if (fs::exists(collection)) {
    const std::string text = read_text(collection);
    const std::regex reference("file=\"([^\"]+)\"");
    for (auto match = std::sregex_iterator(text.begin(), text.end(), reference);
         match != std::sregex_iterator(); ++match) {
      INFO(collection.string() << " lists " << (*match)[1].str());
      CHECK(fs::exists(collection.parent_path() / (*match)[1].str()));
    }
  }
}

}  // namespace

TEST_CASE("Every malformed input ends with a clear error, no crash, hang or partial output",
          "[malformed]") {
  const fs::path work_root = fs::temp_directory_path() / "scree_malformed";
  const std::vector<Expectation> rows = read_expectations(work_root);
  REQUIRE(rows.size() >= 40);
  std::size_t failing_rows = 0;
  for (const Expectation& row : rows) {
    INFO("row " << row.name);
    const fs::path work = work_root / row.name;
    fs::remove_all(work);
    fs::create_directories(work);
    if (row.setup != "-") {
      std::istringstream words(row.setup);
      std::string verb, source, target;
      words >> verb >> source >> target;
      REQUIRE(verb == "copy");
      fs::copy(fs::path(SCREE_MALFORMED_DIRECTORY) / "inputs" / source, work / target,
               fs::copy_options::recursive);
    }
    REQUIRE(row.command.size() >= 1);
    const scree::testing::ToolRun run = scree::testing::run_tool(
        executable_of(row.command[0]), {row.command.begin() + 1, row.command.end()}, 60.0);
    INFO("output:\n" << run.output);
    CHECK_FALSE(run.timed_out);
    CHECK(run.signal_number == 0);
    REQUIRE(run.exited);
    CHECK(run.exit_code == row.exit_code);
    CHECK(line_with_both(run.output, row.message, row.file));
    check_no_output_passed_off_as_complete(work, row);
    if (row.exit_code != 0) ++failing_rows;
  }
  CHECK(failing_rows >= 40);
}
