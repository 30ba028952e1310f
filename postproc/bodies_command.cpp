// `scree-postproc bodies`: body trajectories and orientations from OUTPUT_DIR/body_poses.csv as
// per-body CSV files with derived columns (body_trajectory.hpp), a summary and a PNG plot.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "postproc/body_plot.hpp"
#include "postproc/body_poses.hpp"
#include "postproc/body_trajectory.hpp"
#include "postproc/command_line.hpp"
#include "postproc/frame_series.hpp"
#include "postproc/subcommands.hpp"
#include "solver/io/body_table.hpp"

namespace scree::postproc {

namespace {

// "0,3,5" -> {0, 3, 5}, each checked against the table.
std::vector<std::uint32_t> parse_body_list(const std::string& text, std::uint32_t body_count) {
  std::vector<std::uint32_t> bodies;
  std::istringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const double value = parse_number(item, "--bodies");
    if (value < 0 || value != std::floor(value)) {
      throw std::invalid_argument("--bodies: '" + item + "' is not a body index (0, 1, ...)");
    }
    if (value >= body_count) {
      throw std::invalid_argument("--bodies: body " + item + " is not in body_poses.csv (it has " +
                                  std::to_string(body_count) + " bodies, 0 .. " +
                                  std::to_string(body_count == 0 ? 0 : body_count - 1) + ")");
    }
    bodies.push_back(static_cast<std::uint32_t>(value));
  }
  if (bodies.empty()) throw std::invalid_argument("--bodies: give indices such as 0,3,5");
  return bodies;
}

std::string body_csv_name(std::uint32_t body) {
  char name[40];
  std::snprintf(name, sizeof(name), "body_%06u.csv", body);
  return name;
}

}  // namespace

int run_bodies_command(const std::vector<std::string>& arguments) {
  const CommandLine line(arguments, {{"--out", 1},
                                     {"--output", 1},
                                     {"--case", 1},
                                     {"--bodies", 1},
                                     {"--no-plot", 0},
                                     {"--help", 0}});
  if (line.has("--help")) {
    std::cout << "scree-postproc bodies OUTPUT_DIR [--output DIR] [--case CASE_DIR]\n"
                 "    [--bodies 0,3,5] [--no-plot]\n"
                 "Reads OUTPUT_DIR/body_poses.csv and writes to DIR (default OUTPUT_DIR/bodies):\n"
                 "body_NNNNNN.csv per body (centre, displacement, quaternion, rotation angle,\n"
                 "z-y-x Euler angles in degrees, velocities), summary.csv and trajectories.png\n"
                 "(x and z against time, the x-z path, the rotation angle). --bodies keeps only\n"
                 "the listed bodies; body names come from the case's bodies.txt when found.\n";
    return 0;
  }
  if (line.positional().size() != 1) {
    throw std::invalid_argument("give exactly one OUTPUT_DIR (the solver output folder)");
  }
  const std::string output_directory = line.positional()[0];
  const std::string poses_path = body_poses_path(output_directory);
  if (!std::filesystem::exists(poses_path) &&
      !std::filesystem::is_directory(std::filesystem::path(output_directory) / "frames")) {
    throw std::runtime_error(poses_path + " does not exist and '" + output_directory +
                             "' has no frames/ either: it is not the output folder of a solver "
                             "run; run the solver first (scree-solver CASE_DIR " +
                             output_directory +
                             "), or give the output folder of the run you meant");
  }
  if (!std::filesystem::exists(poses_path)) {
    throw std::runtime_error(poses_path +
                             " does not exist: the run has no rigid bodies, or the solver that "
                             "wrote it is older than body_poses.csv (rerun it)");
  }
  const BodyPoseTable table = read_body_poses(poses_path);
  if (table.times.empty() || table.body_count == 0) {
    throw std::runtime_error(poses_path + " has a header but no rows (the run wrote no frame yet)");
  }
  if (table.dropped_incomplete_time >= 0.0) {
    std::cout << "bodies: the rows of t = " << table.dropped_incomplete_time
              << " s are incomplete (a running solver?) and left out\n";
  }
  std::vector<std::uint32_t> bodies;
  if (line.has("--bodies")) {
    bodies = parse_body_list(line.text("--bodies", ""), table.body_count);
  } else {
    for (std::uint32_t b = 0; b < table.body_count; ++b) bodies.push_back(b);
  }

  // Names from the case's body table, when there is one (optional: the poses are enough).
  std::vector<std::string> names(table.body_count);
  try {
    const std::string case_directory =
        find_case_directory(output_directory, line.text("--case", ""));
    const std::string table_path = io::body_table_path(case_directory);
    if (std::filesystem::exists(table_path)) {
      const io::BodyTable body_table = io::read_body_table(table_path);
      for (const io::BodyRecord& record : body_table.bodies)
        if (record.index < names.size()) names[record.index] = record.name;
      if (body_table.bodies.size() != table.body_count) {
        std::cerr << "scree-postproc bodies: warning: " << table_path << " lists "
                  << body_table.bodies.size() << " bodies, " << poses_path << " "
                  << table.body_count << " (is --case the case of this run?)\n";
      }
    }
  } catch (const std::exception&) {
    if (line.has("--case")) throw;  // asked for explicitly: a problem is an error
  }

  const std::string destination_text =
      line.has("--output") ? line.text("--output", "") : line.text("--out", "");
  const std::filesystem::path destination = destination_text.empty()
                                                ? std::filesystem::path(output_directory) / "bodies"
                                                : std::filesystem::path(destination_text);
  std::filesystem::create_directories(destination);

  std::vector<BodyTrajectory> trajectories;
  std::vector<BodyMotionSummary> summaries;
  for (std::uint32_t body : bodies) {
    BodyTrajectory trajectory = make_body_trajectory(table, body);
    trajectory.name = names[body];
    write_body_trajectory_csv((destination / body_csv_name(body)).string(), trajectory);
    summaries.push_back(summarize_body_motion(trajectory));
    trajectories.push_back(std::move(trajectory));
  }
  write_body_summary_csv((destination / "summary.csv").string(), summaries);
  std::cout << "bodies: " << bodies.size() << " of " << table.body_count << " bodies, "
            << table.times.size() << " output times (" << table.times.front() << " .. "
            << table.times.back() << " s) from " << poses_path << "\n"
            << format_body_summary(summaries);
  if (!line.has("--no-plot")) {
    const std::string png = (destination / "trajectories.png").string();
    plot_body_trajectories(png, trajectories);
    std::cout << "bodies: plot -> " << png << "\n";
  }
  std::cout << "bodies: per-body CSV and summary.csv -> " << destination.string() << "\n";
  return 0;
}

}  // namespace scree::postproc
