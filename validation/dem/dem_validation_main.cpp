// scree-validate-dem --output DIR [--quick] [--threads N] [--case NAME ...] [--resolution I]
//                    [--backend cpu|gpu] [--buoyancy-sides N,N,...]
// Runs the DEM validation scenes and the DEM stability map on the CPU backend and writes one
// result record per (case, resolution) into DIR/results/ and the map into DIR/stability/dem.json
// (validation/README.md). --quick: the coarsest resolution only, buoyancy left out. --case NAME
// (repeatable): only these families (dem_restitution, dem_contact_time, dem_incline,
// dem_oblique, buoyancy, stability). --resolution I: only the I-th resolution (0: coarsest).
// --backend gpu runs the buoyancy scene on the CUDA backend (the dry scenes stay on the CPU);
// --buoyancy-sides gives its cube sides in particles (default 4,6,8). Exit
// status 0 when every headline is within its tolerance (buoyancy's 3 % draft metric is reported but
// not counted: its 8 % guard is), 1 otherwise, 2 on a usage error.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "dem_validation.hpp"

namespace {

int usage(const char* message) {
  std::fprintf(
      stderr,
      "%s\nusage: scree-validate-dem --output DIR [--quick] [--threads N] "
      "[--case NAME ...] [--resolution I] [--backend cpu|gpu] [--buoyancy-sides N,N,...]\n",
      message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace scree::dem_validation;
  Options options;
  std::string output;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--quick") {
      options.quick = true;
    } else if (argument == "--output" && i + 1 < argc) {
      output = argv[++i];
    } else if (argument == "--threads" && i + 1 < argc) {
      char* end = nullptr;
      const long threads = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || threads < 1 || threads > 1024)
        return usage("--threads: a whole number >= 1");
      options.threads = static_cast<int>(threads);
    } else if (argument == "--resolution" && i + 1 < argc) {
      char* end = nullptr;
      const long index = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || index < 0 || index > 200)
        return usage("--resolution: a whole number >= 0");
      options.resolution = static_cast<int>(index);
    } else if (argument == "--backend" && i + 1 < argc) {
      options.backend = argv[++i];
      if (options.backend != "cpu" && options.backend != "gpu")
        return usage("--backend: cpu or gpu");
    } else if (argument == "--buoyancy-sides" && i + 1 < argc) {
      std::string list = argv[++i];
      for (std::size_t start = 0; start <= list.size();) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        char* end = nullptr;
        const long side = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || side < 2 || side > 200)
          return usage("--buoyancy-sides: whole numbers in [2, 200], e.g. 12,16,20");
        options.buoyancy_sides.push_back(static_cast<int>(side));
        start = comma + 1;
      }
    } else if (argument == "--case" && i + 1 < argc) {
      options.cases.push_back(argv[++i]);
    } else if (argument == "--help" || argument == "-h") {
      usage("scree-validate-dem: DEM validation scenes and stability map");
      return 0;
    } else {
      return usage(("unknown or incomplete argument: " + argument).c_str());
    }
  }
  if (output.empty()) return usage("--output DIR is required");
  try {
    const ValidationRun run = run_validation(options, output);
    bool pass = true;
    for (const ResultRecord& record : run.records) pass = pass && record.gate_metric().pass;
    std::printf("%s\n", pass ? "all headlines within their tolerances"
                             : "SOME HEADLINES OUTSIDE THEIR TOLERANCES");
    return pass ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "scree-validate-dem: %s\n", error.what());
    return 1;
  }
}
