// scree-measure: one validation measure on one solver output folder, as JSON
// (validation/README.md). Exit 0 on success, 2 on a usage error, 1 when the measure fails
// (unreadable frames, missing reference), with one message naming the problem.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "postproc/frame_series.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/case_parameters.hpp"
#include "validation/measure.hpp"

namespace {

void print_usage(std::FILE* stream) {
  std::fprintf(stream,
               "usage: scree-measure KIND OUTPUT_DIR [--case CASE_DIR] [--json FILE] "
               "[--KEY VALUE ...]\n       scree-measure list\nkinds:\n");
  for (const auto& entry : scree::validation::measure_registry())
    std::fprintf(stream, "  %-24s %s\n", entry.kind, entry.description);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace scree::validation;
  if (argc >= 2 && std::string(argv[1]) == "list") {
    print_usage(stdout);
    return 0;
  }
  if (argc < 3 || (argc - 3) % 2 != 0) {
    print_usage(stderr);
    return 2;
  }
  const std::string kind = argv[1];
  const MeasureEntry* entry = nullptr;
  for (const auto& candidate : measure_registry())
    if (kind == candidate.kind) entry = &candidate;
  if (!entry) {
    std::fprintf(stderr, "scree-measure: unknown kind '%s'\n", kind.c_str());
    print_usage(stderr);
    return 2;
  }
  MeasureRequest request;
  request.output_directory = argv[2];
  std::string case_directory, json_path;
  for (int i = 3; i + 1 < argc; i += 2) {
    std::string key = argv[i];
    if (key.rfind("--", 0) != 0) {
      std::fprintf(stderr, "scree-measure: expected --KEY VALUE, got '%s'\n", argv[i]);
      return 2;
    }
    key = key.substr(2);
    if (key == "case")
      case_directory = argv[i + 1];
    else if (key == "json")
      json_path = argv[i + 1];
    else
      request.options[key] = argv[i + 1];
  }
  try {
    request.case_directory =
        scree::postproc::find_case_directory(request.output_directory, case_directory);
    request.parameters =
        scree::io::read_case_parameters(request.case_directory + "/parameters.txt");
    const std::string json = measure_result_json(kind, entry->function(request));
    if (json_path.empty())
      std::cout << json;
    else
      scree::io::write_file_atomically(json_path, json);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "scree-measure %s: %s\n", kind.c_str(), error.what());
    return 1;
  }
  return 0;
}
