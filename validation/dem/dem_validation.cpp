// The families in order, their records and the stability map written as they finish.
#include "dem_validation.hpp"

#include <cstdio>
#include <filesystem>

#include "solver/io/atomic_file.hpp"

namespace scree::dem_validation {

namespace {

struct Family {
  const char* name;
  std::vector<ResultRecord> (*run)(const Options&);
};

const Family kFamilies[] = {
    {"dem_restitution", run_restitution}, {"dem_contact_time", run_contact_time},
    {"dem_incline", run_incline},         {"dem_oblique", run_oblique},
    {"buoyancy", run_buoyancy},
};

bool selected(const Options& options, const std::string& name) {
  if (options.cases.empty()) return true;
  for (const std::string& wanted : options.cases)
    if (wanted == name) return true;
  return false;
}

}  // namespace

ValidationRun run_validation(const Options& options, const std::string& output_directory) {
  namespace fs = std::filesystem;
  if (!output_directory.empty()) {
    fs::create_directories(fs::path(output_directory) / "results");
    fs::create_directories(fs::path(output_directory) / "stability");
  }
  ValidationRun run;
  for (const Family& family : kFamilies) {
    if (!selected(options, family.name)) continue;
    std::printf("== %s%s\n", family.name, options.quick ? " (quick)" : "");
    std::fflush(stdout);
    const std::vector<ResultRecord> records = family.run(options);
    for (const ResultRecord& record : records) {
      if (!output_directory.empty())
        io::write_file_atomically(
            (fs::path(output_directory) / "results" / record_file_name(record)).string(),
            record_json(record));
      run.records.push_back(record);
    }
    std::printf("%s", record_table(records).c_str());
    std::fflush(stdout);
  }
  if (selected(options, "stability")) {
    std::printf("== stability map (DEM)\n");
    std::fflush(stdout);
    run.stability = run_stability_map(options);
    if (!output_directory.empty())
      io::write_file_atomically((fs::path(output_directory) / "stability" / "dem.json").string(),
                                stability_json(run.stability));
    std::printf("%s", stability_table(run.stability).c_str());
  }
  if (!run.records.empty()) std::printf("\n== summary\n%s", record_table(run.records).c_str());
  std::fflush(stdout);
  return run;
}

}  // namespace scree::dem_validation
