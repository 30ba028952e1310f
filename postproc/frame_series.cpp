#include "postproc/frame_series.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "solver/io/frame.hpp"

namespace scree::postproc {

namespace filesystem = std::filesystem;

namespace {

// Parses "frame_NNNNNN.bin"; false for any other name.
bool parse_frame_file_name(const std::string& name, std::uint64_t& index) {
  const std::string prefix = "frame_";
  const std::string suffix = ".bin";
  if (name.size() <= prefix.size() + suffix.size()) return false;
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 18) return false;
  for (char character : digits)
    if (character < '0' || character > '9') return false;
  index = std::stoull(digits);
  return true;
}

}  // namespace

FrameSeries list_frames(const std::string& output_directory) {
  const filesystem::path frames_directory = filesystem::path(output_directory) / "frames";
  if (!filesystem::is_directory(frames_directory)) {
    throw std::runtime_error("'" + frames_directory.string() +
                             "' does not exist: give the output folder of a solver run "
                             "(the one holding frames/ and run.json)");
  }
  FrameSeries series;
  for (const auto& item : filesystem::directory_iterator(frames_directory)) {
    if (!item.is_regular_file()) continue;
    FrameEntry entry;
    entry.file_name = item.path().filename().string();
    if (!parse_frame_file_name(entry.file_name, entry.index)) continue;
    entry.path = item.path().string();
    series.frames.push_back(entry);
  }
  std::sort(series.frames.begin(), series.frames.end(),
            [](const FrameEntry& a, const FrameEntry& b) { return a.index < b.index; });
  for (std::size_t i = 1; i < series.frames.size(); ++i) {
    for (std::uint64_t gap = series.frames[i - 1].index + 1; gap < series.frames[i].index; ++gap)
      series.missing_names.push_back(io::frame_file_name(gap));
  }
  return series;
}

std::vector<FrameEntry> every_nth_frame(const std::vector<FrameEntry>& frames,
                                        std::uint64_t every) {
  if (every == 0) throw std::invalid_argument("--every must be at least 1");
  std::vector<FrameEntry> kept;
  for (const FrameEntry& entry : frames)
    if (entry.index % every == 0) kept.push_back(entry);
  return kept;
}

std::string find_case_directory(const std::string& output_directory,
                                const std::string& explicit_case) {
  std::vector<filesystem::path> candidates;
  if (!explicit_case.empty()) {
    candidates.push_back(explicit_case);
  } else {
    candidates.push_back(filesystem::path(output_directory) / "case");
    candidates.push_back(filesystem::path(output_directory) / ".." / "case");
  }
  std::string tried;
  for (const filesystem::path& candidate : candidates) {
    if (filesystem::is_regular_file(candidate / "parameters.txt"))
      return candidate.lexically_normal().string();
    tried += (tried.empty() ? "" : ", ") + (candidate / "parameters.txt").string();
  }
  throw std::runtime_error("cannot find the case parameters (tried " + tried +
                           "); pass the case folder with --case DIR");
}

}  // namespace scree::postproc
