// Validation measures: each reads one solver output folder (frames, body_poses.csv, run.json)
// and its case folder, and returns named numbers (errors, times, peaks) and time series that
// validation/validate.py compares with the tolerances in cases/<name>/validation.json.
// `scree-measure KIND OUTPUT_DIR [--case CASE_DIR] [--reference FILE] [--KEY VALUE ...]` runs
// one measure and writes its result as JSON (validation/README.md, "scree-measure").
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "solver/io/case_parameters.hpp"

namespace scree::validation {

struct MeasureRequest {
  std::string output_directory;
  std::string case_directory;
  io::CaseParameters parameters;               // the case's parameters.txt
  std::map<std::string, std::string> options;  // --key value pairs after the folder

  // The option's value; throws std::invalid_argument naming the option when it is absent
  // (without a fallback) or not a number.
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
};

// A table of numbers with named columns (a time series, a profile).
struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

struct MeasureResult {
  std::vector<std::pair<std::string, double>> values;  // in report order
  std::vector<std::pair<std::string, Series>> series;
  void add(const std::string& name, double value) { values.emplace_back(name, value); }
};

using MeasureFunction = MeasureResult (*)(const MeasureRequest&);

struct MeasureEntry {
  const char* kind;
  const char* description;
  MeasureFunction function;
};

// Every measure scree-measure knows (measure_registry.cpp).
const std::vector<MeasureEntry>& measure_registry();

// The result as one JSON object {"kind": ..., "values": {...}, "series": {...}}.
std::string measure_result_json(const std::string& kind, const MeasureResult& result);

}  // namespace scree::validation
