#include "solver/app/run_options.hpp"

#include <stdexcept>

namespace scree {

std::string run_usage() {
  return "usage: scree-solver CASE_DIR OUTPUT_DIR [options]\n"
         "  --backend cpu|gpu|auto  where to run (default cpu; auto: the GPU when one is usable)\n"
         "  --threads N         OpenMP threads for the cpu backend\n"
         "  --restart           continue from the last complete frame in OUTPUT_DIR/frames\n"
         "  --time-max T        stop at simulated time T (overrides TimeMax)\n"
         "  --max-steps N       stop after N steps (benchmarks)\n"
         "  --quiet             no progress line\n";
}

RunOptions parse_run_options(int argc, char** argv) {
  RunOptions options;
  int positional = 0;
  auto value_of = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value\n" + run_usage());
    return argv[++i];
  };
  auto number_of = [&](int& i, const std::string& flag) -> double {
    const std::string text = value_of(i, flag);
    try {
      std::size_t used = 0;
      const double value = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
      return value;
    } catch (const std::exception&) {
      throw std::invalid_argument(flag + " expects a number, got '" + text + "'\n" + run_usage());
    }
  };
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--backend") {
      options.backend = value_of(i, argument);
      if (options.backend != "cpu" && options.backend != "gpu" && options.backend != "auto")
        throw std::invalid_argument("--backend must be cpu, gpu or auto\n" + run_usage());
    } else if (argument == "--threads") {
      options.threads = static_cast<int>(number_of(i, argument));
      if (options.threads < 1) throw std::invalid_argument("--threads must be at least 1");
    } else if (argument == "--restart") {
      options.restart = true;
    } else if (argument == "--time-max") {
      options.time_max = number_of(i, argument);
      if (!(options.time_max > 0)) throw std::invalid_argument("--time-max must be positive");
    } else if (argument == "--max-steps") {
      const double steps = number_of(i, argument);
      if (!(steps >= 1)) throw std::invalid_argument("--max-steps must be at least 1");
      options.max_steps = static_cast<std::uint64_t>(steps);
    } else if (argument == "--quiet") {
      options.quiet = true;
    } else if (argument == "-h" || argument == "--help") {
      throw std::invalid_argument(run_usage());
    } else if (!argument.empty() && argument[0] == '-') {
      throw std::invalid_argument("unknown option '" + argument + "'\n" + run_usage());
    } else if (positional == 0) {
      options.case_directory = argument;
      ++positional;
    } else if (positional == 1) {
      options.output_directory = argument;
      ++positional;
    } else {
      throw std::invalid_argument("unexpected argument '" + argument + "'\n" + run_usage());
    }
  }
  if (positional != 2) throw std::invalid_argument(run_usage());
  return options;
}

}  // namespace scree
