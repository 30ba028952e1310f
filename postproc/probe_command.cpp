// `scree-postproc probe`: probe time series of a run, compared with measured records.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "postproc/command_line.hpp"
#include "postproc/frame_series.hpp"
#include "postproc/probe_comparison.hpp"
#include "postproc/probe_plot.hpp"
#include "postproc/probe_series.hpp"
#include "postproc/subcommands.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/case_directory.hpp"

namespace scree::postproc {

namespace {

// A run folder whose frames/ holds no frame: an empty result (a .pvd, a CSV without rows) would
// pass for a finished one.
void require_frames(const FrameSeries& series, const std::string& output_directory) {
  if (!series.frames.empty()) return;
  throw std::runtime_error("'" + (std::filesystem::path(output_directory) / "frames").string() +
                           "' holds no frame file (frame_NNNNNN.bin): run the solver first "
                           "(scree-solver CASE_DIR " +
                           output_directory + "), or give the output folder of the run you meant");
}

// The error table (records that exist) and the plot, shared by probe and probe-compare.
void compare_and_plot(const CommandLine& line, const ProbeSeries& series,
                      const ProbeDefinitions& definitions, const std::string& csv_path) {
  std::vector<std::string> reference_paths = definitions.references;
  for (const std::string& path : line.all_values("--reference")) reference_paths.push_back(path);
  std::vector<ReferenceRecord> records;
  for (const std::string& path : reference_paths) {
    if (!std::filesystem::exists(path)) {
      std::cerr << "scree-postproc probe: reference record '" << path
                << "' not found, not compared\n";
      continue;
    }
    records.push_back(read_reference_record(path));
  }
  const double threshold = line.number("--impact-threshold", 1000.0);
  const std::vector<ProbeComparison> comparisons =
      compare_probes(series, definitions, records, threshold);
  if (!comparisons.empty()) {
    const std::string table = format_comparison_table(comparisons, threshold);
    const std::string errors_path = line.text("--errors", csv_path + ".errors.txt");
    io::write_file_atomically(errors_path, table);
    std::cout << table << "probe: error table -> " << errors_path << "\n";
  }
  if (line.has("--plot")) {
    plot_probe_series(line.text("--plot", ""), series, comparisons);
    std::cout << "probe: plot -> " << line.text("--plot", "") << "\n";
  }
}

}  // namespace

int run_probe_command(const std::vector<std::string>& arguments) {
  const CommandLine line(arguments, {{"--out", 1},
                                     {"--case", 1},
                                     {"--plot", 1},
                                     {"--reference", 1},
                                     {"--errors", 1},
                                     {"--impact-threshold", 1},
                                     {"--every", 1},
                                     {"--help", 0}});
  if (line.has("--help")) {
    std::cout
        << "scree-postproc probe OUTPUT_DIR PROBEFILE --out CSV [--case DIR] [--plot PNG]\n"
           "    [--reference FILE]... [--errors FILE] [--impact-threshold PA] [--every N]\n"
           "Pressure (Pa, Shepard-normalised Wendland interpolation of the fluid, h of the case)\n"
           "at the probe file's points and water level (m) on its gauge lines, one CSV row per\n"
           "frame. The case is --case, else OUTPUT_DIR/case, else OUTPUT_DIR/../case.\n"
           "Records (the probe file's 'reference' lines and --reference) that exist are\n"
           "compared: error table to --errors (default CSV with .errors.txt) and stdout.\n";
    return 0;
  }
  if (line.positional().size() != 2) throw std::invalid_argument("give OUTPUT_DIR and PROBEFILE");
  const std::string output_directory = line.positional()[0];
  const std::string csv_path = line.values("--out").front();
  const ProbeDefinitions definitions = read_probe_definitions(line.positional()[1]);
  require_frames(list_frames(output_directory), output_directory);
  const std::string case_directory = find_case_directory(output_directory, line.text("--case", ""));
  const io::CaseParameters parameters =
      io::read_case_parameters(io::case_parameters_path(case_directory));
  const double every = line.number("--every", 1.0);
  if (every < 1.0 || every != std::floor(every))
    throw std::invalid_argument("--every: give a whole number >= 1");

  const ProbeSeries series = compute_probe_series(output_directory, parameters, definitions,
                                                  static_cast<std::uint64_t>(every));
  for (const std::string& skipped : series.skipped)
    std::cerr << "scree-postproc probe: skipped " << skipped << "\n";
  write_probe_csv(csv_path, series);
  std::cout << "probe: " << series.time.size() << " frames x " << series.names.size()
            << " probes -> " << csv_path << "\n";

  compare_and_plot(line, series, definitions, csv_path);
  return series.skipped.empty() ? 0 : 1;
}

}  // namespace scree::postproc

namespace scree::postproc {

int run_probe_compare_command(const std::vector<std::string>& arguments) {
  const CommandLine line(arguments, {{"--plot", 1},
                                     {"--reference", 1},
                                     {"--errors", 1},
                                     {"--impact-threshold", 1},
                                     {"--help", 0}});
  if (line.has("--help") || line.positional().size() != 2) {
    std::cout << "scree-postproc probe-compare CSV PROBEFILE [--plot PNG] [--reference FILE]...\n"
                 "    [--errors FILE] [--impact-threshold PA]\n"
                 "The error table and plot of `probe` from a probe CSV already computed (e.g. on\n"
                 "the GPU machine, which has no gnuplot).\n";
    if (!line.has("--help")) throw std::invalid_argument("give CSV and PROBEFILE");
    return 0;
  }
  const std::string csv_path = line.positional()[0];
  const ProbeSeries series = read_probe_csv(csv_path);
  compare_and_plot(line, series, read_probe_definitions(line.positional()[1]), csv_path);
  return 0;
}

}  // namespace scree::postproc
