// scree-solver: runs a case directory written by scree-gencase.
#include <iostream>

#include "solver/app/run_options.hpp"
#include "solver/app/simulation_run.hpp"

int main(int argc, char** argv) {
  scree::RunOptions options;
  try {
    options = scree::parse_run_options(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << error.what();
    return 1;
  }
  try {
    const scree::RunResult result = scree::run_simulation(options, std::cerr);
    return result.exit_code;
  } catch (const std::exception& error) {
    std::cerr << "scree-solver: error: " << error.what() << "\n";
    return 1;
  }
}
