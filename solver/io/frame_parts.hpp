// A frame written in parts, one per rank (docs/formats.md, "Frame in parts"): each rank writes
// its particles to frames/frame_NNNNNN.parts/part_RRRR.bin, then rank 0 writes
// frames/frame_NNNNNN.bin, the manifest: the frame's header, metadata and table fields (bodies)
// with no particles, the part count, each part's particle count and a write id that every part
// repeats. read_frame() merges the parts (in rank order) into one frame, so every reader
// (restart on any rank count, postproc, validation) sees one frame. The manifest is written last
// and atomically: a frame is complete when its manifest exists and every part it names is there
// with the same write id and particle count; anything else raises FrameError naming the part.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solver/io/frame.hpp"

namespace scree::io {

// "<folder>/frame_000042.parts/part_0003.bin" for "<folder>/frame_000042.bin" and part 3.
std::string frame_part_path(const std::string& frame_path, int part);

// Writes the particle fields of `frame` (this rank's particles) as part `part` of the frame at
// `frame_path` (atomically; creates the parts folder).
void write_frame_part(const std::string& frame_path, int part, const std::string& write_id,
                      const Frame& frame);

// Writes the manifest of a frame whose parts (part_counts.size() of them, part r holding
// part_counts[r] particles) are written: `frame` without its particle fields. Then removes
// parts beyond the count left by an earlier write of this frame index.
void write_frame_manifest(const std::string& frame_path, const std::string& write_id,
                          const std::vector<std::uint64_t>& part_counts, const Frame& frame);

// Whether a decoded frame is a manifest, and the frame it describes (parts read and merged).
bool is_frame_manifest(const Frame& frame);
Frame merge_frame_parts(const Frame& manifest, const std::string& frame_path);
// The parts of the manifest's frame numbered in `parts` (ascending), merged into a frame with the
// manifest's tables: one rank's share of a frame when each rank reads some of the parts.
Frame merge_selected_frame_parts(const Frame& manifest, const std::string& frame_path,
                                 const std::vector<std::uint64_t>& parts);
// How many parts the manifest's frame has.
std::uint64_t frame_part_count(const Frame& manifest, const std::string& frame_path);

}  // namespace scree::io
