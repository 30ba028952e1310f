// Disk space for a run's frames, checked before the first step: a run that would fill the disk
// stops before it starts, saying how many bytes it needs and how many are free, instead of
// failing hours later in the middle of a frame write.
#pragma once

#include <cstdint>
#include <string>

#include "solver/io/frame.hpp"

namespace scree {

// Bytes of `frame` as a frame file (header, metadata, field table, data, trailer), computed
// from its fields without encoding it.
std::uint64_t encoded_frame_bytes(const io::Frame& frame);

// Frames a run still writes from `time` to `time_max` every `time_out` seconds (the final frame
// included, and the initial one when `fresh`).
std::uint64_t frames_to_write(double time, double time_max, double time_out, bool fresh);

// Bytes the file system of `folder` has free for this user (statvfs f_bavail * f_frsize).
// Throws std::runtime_error when it cannot be asked.
std::uint64_t available_disk_bytes(const std::string& folder);

// Needed: frame_bytes * (frames + 1) (an atomic write holds one more frame while it renames)
// plus 16 MiB for run.json, CSV logs and the like. Throws std::runtime_error naming `folder`,
// the frames, the bytes needed and available, and what to change, when needed > available.
void require_disk_space(const std::string& folder, std::uint64_t frame_bytes, std::uint64_t frames,
                        std::uint64_t available_bytes);

}  // namespace scree
