// The last row of every body in a run's body_poses.csv (solver/app/body_pose_log.hpp), for the
// tests that compare runs on several ranks with one rank's.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace scree::testing {

// Per body in id order: x y z qw qx qy qz vx vy vz of its last row.
inline std::vector<std::vector<double>> last_body_poses(const std::filesystem::path& csv) {
  std::ifstream poses(csv);
  std::string line;
  std::getline(poses, line);  // the header
  std::map<int, std::vector<double>> last_row;
  while (std::getline(poses, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double time = 0.0;
    int body = 0;
    fields >> time >> body;
    std::vector<double> values(10);
    for (double& value : values) fields >> value;
    last_row[body] = values;
  }
  std::vector<std::vector<double>> rows;
  for (const auto& [body, values] : last_row) rows.push_back(values);
  return rows;
}

}  // namespace scree::testing
