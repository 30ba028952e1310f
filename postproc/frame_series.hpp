// The frames of a solver output folder (OUTPUT_DIR/frames/frame_NNNNNN.bin), in index order,
// with the gaps in the numbering named, and where the case folder of a run is found.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace scree::postproc {

struct FrameEntry {
  std::uint64_t index = 0;
  std::string path;       // full path of the frame file
  std::string file_name;  // "frame_000042.bin"
};

struct FrameSeries {
  std::vector<FrameEntry> frames;          // present frames, ascending index
  std::vector<std::string> missing_names;  // gaps between the first and last present index
};

// Lists OUTPUT_DIR/frames. Throws std::runtime_error naming the folder when it does not exist.
FrameSeries list_frames(const std::string& output_directory);

// Keeps the frames whose index is a multiple of `every` (every >= 1).
std::vector<FrameEntry> every_nth_frame(const std::vector<FrameEntry>& frames, std::uint64_t every);

// The case folder of a run: `explicit_case` when given, else OUTPUT_DIR/case (what `scree run`
// makes), else OUTPUT_DIR/../case. Throws naming the places tried when none has parameters.txt.
std::string find_case_directory(const std::string& output_directory,
                                const std::string& explicit_case);

}  // namespace scree::postproc
