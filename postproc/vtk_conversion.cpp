#include "postproc/vtk_conversion.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "postproc/body_poses.hpp"
#include "postproc/body_surface_frames.hpp"
#include "postproc/frame_series.hpp"
#include "postproc/pvd_collection.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/frame.hpp"

namespace scree::postproc {

namespace filesystem = std::filesystem;

namespace {

const char* compression_name(VtkCompression compression) {
  switch (compression) {
    case VtkCompression::none:
      return "none";
    case VtkCompression::zlib:
      return "zlib";
    case VtkCompression::lz4:
      return "lz4";
  }
  return "unknown";
}

// The settings a .vtp depends on; a change makes every existing .vtp stale.
std::string settings_text(const VtkConversionOptions& options) {
  return "scree-postproc vtk settings 1\n" + options.filter.signature() +
         "\ncompression=" + compression_name(options.compression) + "\n";
}

bool is_newer_or_same(const filesystem::path& output, const filesystem::path& input) {
  std::error_code error;
  const auto output_time = filesystem::last_write_time(output, error);
  if (error) return false;
  const auto input_time = filesystem::last_write_time(input, error);
  if (error) return false;
  return output_time >= input_time;
}

// The bodies' surfaces for the frames of the collection, when the run and its case have what
// they need; otherwise a note says why not.
void write_body_surfaces_for_frames(const VtkConversionOptions& options,
                                    const filesystem::path& destination,
                                    const std::vector<BodyFrameTime>& frames, bool force,
                                    VtkConversionReport& report) {
  const std::string poses_path = body_poses_path(options.output_directory);
  if (!filesystem::exists(poses_path)) {
    report.body_note = "no body_poses.csv in the run (no rigid bodies)";
    return;
  }
  std::string case_directory;
  try {
    case_directory = find_case_directory(options.output_directory, options.case_directory);
  } catch (const std::exception& error) {
    if (!options.case_directory.empty()) throw;
    report.body_note = std::string("no body surfaces: ") + error.what() + " (give --case)";
    return;
  }
  const std::string surfaces_path = case_body_surfaces_path(case_directory);
  if (!filesystem::exists(surfaces_path)) {
    report.body_note = "no body surfaces: " + surfaces_path +
                       " does not exist (rerun a current scree-gencase on the case XML)";
    return;
  }
  const BodySurfaces surfaces = read_body_surfaces(surfaces_path);
  const BodyPoseTable poses = read_body_poses(poses_path);
  BodySurfaceSeriesOptions series_options;
  series_options.destination = destination.string();
  series_options.compression = options.compression;
  series_options.force = force;
  series_options.input_paths = {poses_path, surfaces_path};
  const BodySurfaceSeriesReport series =
      write_body_surface_series(surfaces, poses, frames, series_options);
  report.body_frames = series.written;
  report.body_up_to_date = series.up_to_date;
  report.body_skipped = series.skipped;
  report.body_pvd_path = series.pvd_path;
}

}  // namespace

std::string vtp_file_name(const std::string& base_name, std::uint64_t frame_index) {
  char digits[32];
  std::snprintf(digits, sizeof(digits), "%06llu", static_cast<unsigned long long>(frame_index));
  return base_name + "_" + digits + ".vtp";
}

VtkConversionReport convert_frames_to_vtk(const VtkConversionOptions& options, std::ostream* log) {
  const FrameSeries series = list_frames(options.output_directory);
  const std::vector<FrameEntry> frames = every_nth_frame(series.frames, options.every);
  const filesystem::path destination = options.destination.empty()
                                           ? filesystem::path(options.output_directory) / "vtk"
                                           : filesystem::path(options.destination);
  std::error_code error;
  filesystem::create_directories(destination, error);
  if (error) {
    throw std::runtime_error("cannot create '" + destination.string() + "': " + error.message());
  }

  VtkConversionReport report;
  for (const std::string& name : series.missing_names) {
    std::uint64_t index = std::stoull(name.substr(6, name.size() - 10));
    if (index % options.every == 0) report.missing_names.push_back(name);
  }
  report.pvd_path = (destination / (options.base_name + ".pvd")).string();

  // Times of what was converted before, so that kept .vtp files stay in the collection.
  std::map<std::string, double> previous_times;
  for (const PvdEntry& entry : read_pvd(report.pvd_path)) previous_times[entry.file] = entry.time;

  // Settings changed (or unknown, e.g. an interrupted run after a change): convert everything.
  const filesystem::path settings_path = destination / (options.base_name + ".settings");
  const std::string settings = settings_text(options);
  bool force = options.force;
  if (!filesystem::exists(settings_path) ||
      io::read_whole_file(settings_path.string()) != settings) {
    force = true;
    filesystem::remove(settings_path, error);
  }

  std::vector<PvdEntry> collection;
  std::vector<BodyFrameTime> collected_frames;  // index and time of each collection entry
  const auto collect = [&](std::uint64_t index, double time, const std::string& name) {
    collection.push_back({time, name});
    collected_frames.push_back({index, time});
  };
  for (const FrameEntry& frame_entry : frames) {
    const std::string vtp_name = vtp_file_name(options.base_name, frame_entry.index);
    const filesystem::path vtp_path = destination / vtp_name;
    const auto previous = previous_times.find(vtp_name);
    const bool have_previous = previous != previous_times.end() && filesystem::exists(vtp_path);
    if (!force && have_previous && is_newer_or_same(vtp_path, frame_entry.path)) {
      collect(frame_entry.index, previous->second, vtp_name);
      ++report.up_to_date;
      if (log) *log << frame_entry.file_name << ": " << vtp_name << " is up to date\n";
      continue;
    }
    io::Frame frame;
    try {
      frame = io::read_frame(frame_entry.path);
      make_particle_view(frame, frame_entry.path);  // checks the fields
    } catch (const std::exception& failure) {
      // Damaged, truncated, vanished or foreign: name it, skip it, keep what it gave before.
      report.damaged.push_back(frame_entry.file_name + ": " + failure.what());
      if (have_previous) collect(frame_entry.index, previous->second, vtp_name);
      if (log) {
        *log << frame_entry.file_name << ": skipped, " << failure.what()
             << (have_previous ? " (keeping the earlier " + vtp_name + ")" : std::string()) << "\n";
      }
      continue;
    }
    const ParticleView particles = make_particle_view(frame, frame_entry.path);
    const bool keep_all = options.filter.keeps_everything();
    std::vector<std::uint32_t> selection;
    if (!keep_all) selection = select_particles(particles, options.filter);
    auto poly_data =
        make_particle_poly_data(particles, selection, keep_all, frame.time, frame.step);
    write_poly_data_atomically(vtp_path.string(), poly_data, options.compression);
    collect(frame_entry.index, frame.time, vtp_name);
    ++report.converted;
    if (log) {
      *log << frame_entry.file_name << " -> " << vtp_name << " (" << poly_data->GetNumberOfPoints()
           << " points, t = " << frame.time << " s)\n";
    }
  }
  write_pvd(report.pvd_path, collection);
  io::write_file_atomically(settings_path.string(), settings);
  report.collection_size = collection.size();
  if (options.body_surfaces)
    write_body_surfaces_for_frames(options, destination, collected_frames, force, report);
  return report;
}

}  // namespace scree::postproc
