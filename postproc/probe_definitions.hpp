// A probe file: the points where pressure is sampled and the vertical gauge lines where the
// free-surface elevation is measured, plus optional reference records to compare with.
//
//   # comment (also after the values)
//   point NAME x y z                      pressure (Pa) at a point
//   gauge NAME x y z_bottom z_top [step]  water level (m above z_bottom) on a vertical line;
//                                         step: sampling distance (default dp/4)
//   reference PATH                        a tab-separated record (e.g. SPHERIC .dat): a '#'
//                                         header naming the columns ("Time (s)", "P1 (Pa)" ...),
//                                         then rows; PATH relative to the probe file
#pragma once

#include <array>
#include <string>
#include <vector>

namespace scree::postproc {

struct PressurePoint {
  std::string name;
  std::array<double, 3> position = {0, 0, 0};
};

struct GaugeLine {
  std::string name;
  double x = 0.0, y = 0.0;
  double z_bottom = 0.0, z_top = 0.0;
  double step = 0.0;  // 0: dp/4 of the case
};

struct ProbeDefinitions {
  std::vector<PressurePoint> points;
  std::vector<GaugeLine> gauges;
  std::vector<std::string> references;  // resolved paths
};

// Throws std::invalid_argument naming the file and line for any malformed or unknown line and
// for repeated names.
ProbeDefinitions read_probe_definitions(const std::string& path);
ProbeDefinitions parse_probe_definitions(const std::string& text, const std::string& source,
                                         const std::string& base_directory);

}  // namespace scree::postproc
