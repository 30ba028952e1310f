// `scree-postproc piv` and `scree-postproc piv-compare`.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "postproc/command_line.hpp"
#include "postproc/frame_series.hpp"
#include "postproc/piv_comparison.hpp"
#include "postproc/piv_field.hpp"
#include "postproc/piv_files.hpp"
#include "postproc/piv_time_average.hpp"
#include "postproc/pvd_collection.hpp"
#include "postproc/subcommands.hpp"
#include "solver/io/case_directory.hpp"
#include "solver/io/frame.hpp"

namespace scree::postproc {

namespace {

std::array<double, 3> vector_option(const CommandLine& line, const std::string& option) {
  const std::vector<double> values = line.numbers(option);
  return {values[0], values[1], values[2]};
}

std::string indexed_name(const std::string& base, std::uint64_t index, const char* extension) {
  char digits[32];
  std::snprintf(digits, sizeof(digits), "%06llu", static_cast<unsigned long long>(index));
  return base + "_" + digits + extension;
}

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

int run_piv_command(const std::vector<std::string>& arguments) {
  const CommandLine line(arguments, {{"--origin", 3},
                                     {"--axis1", 3},
                                     {"--axis2", 3},
                                     {"--window", 1},
                                     {"--spacing", 1},
                                     {"--thickness", 1},
                                     {"--min-fill", 1},
                                     {"--out", 1},
                                     {"--case", 1},
                                     {"--every", 1},
                                     {"--compression", 1},
                                     {"--name", 1},
                                     {"--interframe-time", 1},
                                     {"--help", 0}});
  if (line.has("--help")) {
    std::cout
        << "scree-postproc piv OUTPUT_DIR --origin x y z --axis1 x y z --axis2 x y z\n"
           "    --window W --spacing S --thickness T [--min-fill F] [--out DIR] [--case DIR]\n"
           "    [--every N] [--compression none|zlib|lz4] [--name BASE] [--interframe-time DT]\n"
           "A PIV-like field on the plane origin + a axis1 + b axis2 (a, b in [0, 1]): windows of\n"
           "side W every S, light sheet of thickness T, velocity kernel-weighted and\n"
           "Shepard-normalised over each window, masked where the fluid fraction < F (0.5).\n"
           "Per frame in DIR (default OUTPUT_DIR/piv): BASE_NNNNNN.vti, .txt (OpenPIV x y u v\n"
           "flags mask), .csv (PIVlab x, y, u, v, vector type, vorticity); BASE.pvd.\n"
           "--interframe-time DT: the field at frame time t is the trapezoidal time average of\n"
           "the frames in [t, t + DT] (velocity, fluid fraction; valid only where valid in all;\n"
           "vorticity from the averaged field); frames with t + DT past the last are left out.\n";
    return 0;
  }
  if (line.positional().size() != 1) throw std::invalid_argument("give exactly one OUTPUT_DIR");
  const std::string output_directory = line.positional()[0];
  PivPlane plane;
  plane.origin = vector_option(line, "--origin");
  plane.axis1 = vector_option(line, "--axis1");
  plane.axis2 = vector_option(line, "--axis2");
  plane.window = line.numbers("--window").front();
  plane.spacing = line.numbers("--spacing").front();
  plane.thickness = line.numbers("--thickness").front();
  plane.min_fill = line.number("--min-fill", 0.5);
  const VtkCompression compression = parse_vtk_compression(line.text("--compression", "none"));
  const std::string base = line.text("--name", "piv");
  const double every = line.number("--every", 1.0);
  if (every < 1.0 || every != std::floor(every))
    throw std::invalid_argument("--every: give a whole number >= 1");
  // The frames first: a wrong folder is refused before the case is looked for or DIR is made.
  const FrameSeries series = list_frames(output_directory);
  require_frames(series, output_directory);
  const std::string case_directory = find_case_directory(output_directory, line.text("--case", ""));
  const io::CaseParameters parameters =
      io::read_case_parameters(io::case_parameters_path(case_directory));
  const std::filesystem::path destination = line.has("--out")
                                                ? std::filesystem::path(line.text("--out", ""))
                                                : std::filesystem::path(output_directory) / "piv";
  std::filesystem::create_directories(destination);

  const double interframe_time = line.number("--interframe-time", 0.0);
  const bool average = line.has("--interframe-time");
  if (average && !(interframe_time > 0.0))
    throw std::invalid_argument(
        "--interframe-time: give the PIV inter-frame time in seconds (> 0)");

  // Every frame's own field first (the averages need the frames after each one).
  std::vector<FrameEntry> entries;
  std::vector<PivField> fields;
  int skipped = 0;
  for (const FrameEntry& entry :
       every_nth_frame(series.frames, static_cast<std::uint64_t>(every))) {
    io::Frame frame;
    try {
      frame = io::read_frame(entry.path);
      make_particle_view(frame, entry.path);
    } catch (const std::exception& failure) {
      std::cerr << "scree-postproc piv: skipped " << entry.file_name << ": " << failure.what()
                << "\n";
      ++skipped;
      continue;
    }
    const ParticleView particles = make_particle_view(frame, entry.path);
    fields.push_back(extract_piv_field(particles, parameters, plane, frame.time));
    entries.push_back(entry);
  }

  std::vector<InterframeInterval> intervals;
  if (average) {
    std::vector<double> times;
    for (const PivField& field : fields) times.push_back(field.time);
    intervals = interframe_intervals(times, interframe_time);
  }
  std::vector<PvdEntry> collection;
  std::size_t left_out = 0;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const FrameEntry& entry = entries[k];
    PivField field = fields[k];
    std::string averaged_note;
    if (average) {
      const InterframeInterval& interval = intervals[k];
      if (!interval.complete) {
        ++left_out;
        continue;
      }
      std::vector<const PivField*> group;
      for (std::size_t j = interval.first; j <= interval.last; ++j) group.push_back(&fields[j]);
      field = average_piv_fields(group);
      averaged_note = ", average of " + std::to_string(group.size()) + " frames";
    }
    const std::string vti_name = indexed_name(base, entry.index, ".vti");
    write_piv_vti((destination / vti_name).string(), field, compression);
    write_openpiv_text((destination / indexed_name(base, entry.index, ".txt")).string(), field);
    write_pivlab_csv((destination / indexed_name(base, entry.index, ".csv")).string(), field);
    collection.push_back({field.time, vti_name});
    std::size_t valid = 0;
    for (std::uint8_t flag : field.valid) valid += flag;
    std::cout << entry.file_name << " -> " << vti_name << " (" << field.columns << " x "
              << field.rows << " windows, " << valid << " valid" << averaged_note << ")\n";
  }
  if (average && left_out > 0) {
    std::cout << "piv: " << left_out << " frames within --interframe-time " << interframe_time
              << " s of the run's end left out (no frame at t + DT)\n";
  }
  if (average && !fields.empty() && fields.size() > 1 && intervals.front().last == 0) {
    std::cout << "piv: note: --interframe-time " << interframe_time
              << " s is shorter than the frame interval: each field is one frame\n";
  }
  write_pvd((destination / (base + ".pvd")).string(), collection);
  std::cout << "piv: " << collection.size() << " frames -> "
            << (destination / (base + ".pvd")).string() << "\n";
  return skipped == 0 ? 0 : 1;
}

int run_piv_compare_command(const std::vector<std::string>& arguments) {
  const CommandLine line(arguments, {{"--plot", 1},
                                     {"--measured-length-scale", 1},
                                     {"--measured-velocity-scale", 1},
                                     {"--help", 0}});
  if (line.has("--help")) {
    std::cout << "scree-postproc piv-compare SIMULATED MEASURED [--plot PNG]\n"
                 "    [--measured-length-scale K] [--measured-velocity-scale K]\n"
                 "SIMULATED and MEASURED: OpenPIV text (x y u v flags mask) or PIVlab CSV. The\n"
                 "measured positions and velocities are multiplied by the scales (e.g. px -> m).\n"
                 "Prints RMSE and correlation over the vectors valid in both.\n";
    return 0;
  }
  if (line.positional().size() != 2) throw std::invalid_argument("give SIMULATED and MEASURED");
  const PivVectors simulated = read_piv_vectors(line.positional()[0]);
  const PivVectors measured =
      read_piv_vectors(line.positional()[1], line.number("--measured-length-scale", 1.0),
                       line.number("--measured-velocity-scale", 1.0));
  const PivComparison comparison = compare_piv_fields(simulated, measured);
  std::cout << "piv-compare: " << comparison.compared << " vectors valid in both ("
            << comparison.matched << " positions matched)\n"
            << "rmse " << comparison.rmse << " m/s  rmse_u " << comparison.rmse_u << "  rmse_v "
            << comparison.rmse_v << "  correlation " << comparison.correlation << "\n";
  if (line.has("--plot")) {
    plot_piv_comparison(line.text("--plot", ""), comparison);
    std::cout << "piv-compare: plot -> " << line.text("--plot", "") << "\n";
  }
  return 0;
}

}  // namespace scree::postproc
