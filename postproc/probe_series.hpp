// The probe time series of a whole run: one row per readable frame (damaged ones named and
// skipped), written as CSV "time,<probe names...>" (pressure in Pa, levels in m).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postproc/probe_definitions.hpp"
#include "solver/io/case_parameters.hpp"

namespace scree::postproc {

struct ProbeSeries {
  std::vector<std::string> names;  // points then gauges
  std::vector<double> time;
  std::vector<std::vector<double>> values;  // values[row][probe]
  std::vector<std::string> skipped;         // "frame_000003.bin: <reason>"
};

ProbeSeries compute_probe_series(const std::string& output_directory,
                                 const io::CaseParameters& parameters,
                                 const ProbeDefinitions& definitions, std::uint64_t every);

void write_probe_csv(const std::string& path, const ProbeSeries& series);  // atomic
// Reads a CSV written by write_probe_csv (for plots and tests).
ProbeSeries read_probe_csv(const std::string& path);

}  // namespace scree::postproc
