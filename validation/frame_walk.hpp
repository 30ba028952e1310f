// Reading a run's frames one at a time (a 3D run does not fit in memory all at once), and the
// small numeric helpers the measures share.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "solver/io/frame.hpp"

namespace scree::validation {

// Calls `visit` for every frame of OUTPUT_DIR/frames in index order; returns the number of
// frames. Throws std::runtime_error naming the folder when it holds no frame.
std::size_t for_each_frame(const std::string& output_directory,
                           const std::function<void(const io::Frame&)>& visit);

// (x, y) rows of a numeric CSV: lines starting with '#' and a non-numeric header skipped.
// Throws naming the file when it cannot be read or holds no row.
std::vector<std::pair<double, double>> read_two_column_csv(const std::string& path);

// Linear interpolation in (x, y) samples sorted by x, clamped at both ends.
double interpolate(const std::vector<std::pair<double, double>>& samples, double x);

}  // namespace scree::validation
