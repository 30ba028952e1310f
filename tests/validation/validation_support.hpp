// Helpers for the end-to-end validation tests: run the tools, read frames, read reference CSVs.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "solver/io/frame.hpp"

namespace scree::validation {

// Runs a shell command, failing the test (with the command and its exit code) if it fails.
void run_command(const std::string& command);

// gencase then solver into a fresh folder under the test's working directory; returns the
// output folder. `extra_gencase` and `extra_solver` are appended to the command lines.
std::string run_case(const std::string& case_xml, const std::string& name,
                     const std::string& extra_gencase, const std::string& extra_solver);

// All frames of an output folder in order.
std::vector<io::Frame> read_frames(const std::string& output_directory);

// Numeric two-column CSV (lines starting with '#' and the header skipped).
std::vector<std::pair<double, double>> read_reference_table(const std::string& path);

// Linear interpolation of (time, value) samples at t.
double interpolate(const std::vector<std::pair<double, double>>& samples, double t);

}  // namespace scree::validation
