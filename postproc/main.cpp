// scree-postproc: frames of a solver run to what people look at (ParaView files, probe time
// series, PIV-like fields, plots). One subcommand per task; each lives in its own *_command file.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "postproc/subcommands.hpp"

namespace {

void print_usage(std::ostream& out) {
  out << "usage: scree-postproc COMMAND ...\n"
         "  vtk OUTPUT_DIR [--out DIR] [--types fluid,boundary,body]\n"
         "      [--region xmin ymin zmin xmax ymax zmax] [--every N]\n"
         "      [--compression none|zlib|lz4] [--force] [--case DIR] [--no-bodies]\n"
         "  probe OUTPUT_DIR PROBEFILE --out CSV [--case DIR] [--plot PNG]\n"
         "      [--reference FILE]... [--errors FILE] [--every N]\n"
         "  probe-compare CSV PROBEFILE [--plot PNG] [--reference FILE]... [--errors FILE]\n"
         "  piv OUTPUT_DIR --origin x y z --axis1 x y z --axis2 x y z --window W --spacing S\n"
         "      --thickness T [--out DIR] [--case DIR] [--min-fill F] [--every N]\n"
         "      [--interframe-time DT]\n"
         "  piv-compare SIMULATED MEASURED [--plot PNG] [--measured-length-scale K]\n"
         "      [--measured-velocity-scale K]\n"
         "  bodies OUTPUT_DIR [--output DIR] [--case CASE_DIR] [--bodies 0,3,5] [--no-plot]\n"
         "Run a command with --help for details.\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" ||
      arguments[0] == "help") {
    print_usage(arguments.empty() ? std::cerr : std::cout);
    return arguments.empty() ? 2 : 0;
  }
  const std::string command = arguments[0];
  arguments.erase(arguments.begin());
  try {
    if (command == "vtk") return scree::postproc::run_vtk_command(arguments);
    if (command == "probe") return scree::postproc::run_probe_command(arguments);
    if (command == "probe-compare") return scree::postproc::run_probe_compare_command(arguments);
    if (command == "piv") return scree::postproc::run_piv_command(arguments);
    if (command == "piv-compare") return scree::postproc::run_piv_compare_command(arguments);
    if (command == "bodies") return scree::postproc::run_bodies_command(arguments);
    std::cerr << "scree-postproc: unknown command '" << command << "'\n";
    print_usage(std::cerr);
    return 2;
  } catch (const std::invalid_argument& error) {
    std::cerr << "scree-postproc " << command << ": " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "scree-postproc " << command << ": " << error.what() << "\n";
    return 1;
  }
}
