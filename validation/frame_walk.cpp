#include "validation/frame_walk.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "postproc/frame_series.hpp"

namespace scree::validation {

std::size_t for_each_frame(const std::string& output_directory,
                           const std::function<void(const io::Frame&)>& visit) {
  const postproc::FrameSeries series = postproc::list_frames(output_directory);
  if (series.frames.empty())
    throw std::runtime_error(output_directory +
                             "/frames holds no frame: run scree-solver into this folder first");
  for (const auto& entry : series.frames) visit(io::read_frame(entry.path));
  return series.frames.size();
}

std::vector<std::pair<double, double>> read_two_column_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference table " + path);
  std::vector<std::pair<double, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double x = 0.0, y = 0.0;
    if (fields >> x >> y) rows.emplace_back(x, y);
  }
  if (rows.empty()) throw std::runtime_error("reference table " + path + " holds no numeric row");
  std::sort(rows.begin(), rows.end());
  return rows;
}

double interpolate(const std::vector<std::pair<double, double>>& samples, double x) {
  if (samples.empty()) return 0.0;
  if (x <= samples.front().first) return samples.front().second;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (x <= samples[i].first) {
      const double w = (x - samples[i - 1].first) / (samples[i].first - samples[i - 1].first);
      return samples[i - 1].second + w * (samples[i].second - samples[i - 1].second);
    }
  }
  return samples.back().second;
}

}  // namespace scree::validation
