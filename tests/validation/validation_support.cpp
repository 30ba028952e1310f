#include "validation_support.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace scree::validation {

void run_command(const std::string& command) {
  INFO("command: " << command);
  const int status = std::system(command.c_str());
  REQUIRE(status == 0);
}

std::string run_case(const std::string& case_xml, const std::string& name,
                     const std::string& extra_gencase, const std::string& extra_solver) {
  const std::filesystem::path root = std::filesystem::current_path() / ("run_" + name);
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  const std::string case_directory = (root / "case").string();
  const std::string output_directory = (root / "out").string();
  run_command(std::string(SCREE_GENCASE_EXECUTABLE) + " " + case_xml + " " + case_directory + " " +
              extra_gencase + " > " + (root / "gencase.log").string() + " 2>&1");
  run_command(std::string(SCREE_SOLVER_EXECUTABLE) + " " + case_directory + " " + output_directory +
              " --quiet " + extra_solver + " 2> " + (root / "solver.log").string());
  return output_directory;
}

std::vector<io::Frame> read_frames(const std::string& output_directory) {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(output_directory + "/frames"))
    if (entry.path().extension() == ".bin") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<io::Frame> frames;
  for (const auto& path : paths) frames.push_back(io::read_frame(path));
  return frames;
}

std::vector<std::pair<double, double>> read_reference_table(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<std::pair<double, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double a, b;
    if (fields >> a >> b) rows.emplace_back(a, b);
  }
  return rows;
}

double interpolate(const std::vector<std::pair<double, double>>& samples, double t) {
  if (t <= samples.front().first) return samples.front().second;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (t <= samples[i].first) {
      const double w = (t - samples[i - 1].first) / (samples[i].first - samples[i - 1].first);
      return samples[i - 1].second + w * (samples[i].second - samples[i - 1].second);
    }
  }
  return samples.back().second;
}

}  // namespace scree::validation
