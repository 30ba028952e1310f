// `scree-postproc vtk`: the command line of convert_frames_to_vtk.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "postproc/command_line.hpp"
#include "postproc/frame_series.hpp"
#include "postproc/subcommands.hpp"
#include "postproc/vtk_conversion.hpp"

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

}  // namespace

int run_vtk_command(const std::vector<std::string>& arguments) {
  const CommandLine line(arguments, {{"--out", 1},
                                     {"--types", 1},
                                     {"--region", 6},
                                     {"--every", 1},
                                     {"--compression", 1},
                                     {"--force", 0},
                                     {"--case", 1},
                                     {"--no-bodies", 0},
                                     {"--quiet", 0},
                                     {"--help", 0}});
  if (line.has("--help")) {
    std::cout << "scree-postproc vtk OUTPUT_DIR [--out DIR] [--types fluid,boundary,body]\n"
                 "    [--region xmin ymin zmin xmax ymax zmax] [--every N]\n"
                 "    [--compression none|zlib|lz4] [--force] [--quiet] [--case CASE_DIR]\n"
                 "    [--no-bodies]\n"
                 "One .vtp per frame (appended raw binary) and particles.pvd in DIR\n"
                 "(default OUTPUT_DIR/vtk). Frames whose .vtp is newer are kept unless --force.\n"
                 "With OUTPUT_DIR/body_poses.csv and CASE_DIR/body_surfaces.vtp (CASE_DIR found\n"
                 "as for probe when not given) also bodies_NNNNNN.vtp and bodies.pvd: the bodies'\n"
                 "surfaces moved by each frame's poses (--no-bodies: not).\n";
    return 0;
  }
  if (line.positional().size() != 1) {
    throw std::invalid_argument("give exactly one OUTPUT_DIR (the solver output folder)");
  }
  VtkConversionOptions options;
  options.output_directory = line.positional()[0];
  require_frames(list_frames(options.output_directory), options.output_directory);
  options.destination = line.text("--out", "");
  if (line.has("--types"))
    options.filter.keep_type = parse_particle_types(line.text("--types", ""));
  if (line.has("--region")) {
    const std::vector<double> region = line.numbers("--region");
    options.filter.has_region = true;
    for (int axis = 0; axis < 3; ++axis) {
      options.filter.region_min[axis] = region[axis];
      options.filter.region_max[axis] = region[axis + 3];
      if (region[axis] > region[axis + 3]) {
        throw std::invalid_argument("--region: min above max on axis " +
                                    std::string(1, "xyz"[axis]));
      }
    }
  }
  const double every = line.number("--every", 1.0);
  if (every < 1.0 || every != static_cast<double>(static_cast<std::uint64_t>(every))) {
    throw std::invalid_argument("--every: give a whole number >= 1");
  }
  options.every = static_cast<std::uint64_t>(every);
  options.compression = parse_vtk_compression(line.text("--compression", "none"));
  options.force = line.has("--force");
  options.case_directory = line.text("--case", "");
  options.body_surfaces = !line.has("--no-bodies");

  const VtkConversionReport report =
      convert_frames_to_vtk(options, line.has("--quiet") ? nullptr : &std::cout);
  for (const std::string& name : report.missing_names)
    std::cerr << "scree-postproc vtk: " << name << " is missing (gap in the numbering)\n";
  for (const std::string& problem : report.damaged)
    std::cerr << "scree-postproc vtk: skipped " << problem << "\n";
  std::cout << "vtk: " << report.converted << " converted, " << report.up_to_date << " up to date, "
            << report.damaged.size() << " damaged, " << report.missing_names.size() << " missing; "
            << report.pvd_path << " lists " << report.collection_size << " frames\n";
  for (const std::string& problem : report.body_skipped)
    std::cerr << "scree-postproc vtk: no body surfaces for " << problem << "\n";
  if (!report.body_pvd_path.empty()) {
    std::cout << "vtk: body surfaces for " << report.body_frames << " frames ("
              << report.body_up_to_date << " up to date); " << report.body_pvd_path << "\n";
  } else if (options.body_surfaces && report.body_note.find("no body_poses.csv") != 0) {
    std::cout << "vtk: " << report.body_note << "\n";
  }
  return report.damaged.empty() && report.missing_names.empty() && report.body_skipped.empty() ? 0
                                                                                               : 1;
}

}  // namespace scree::postproc
