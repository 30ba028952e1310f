// Reading part of a frame file: its layout (header, metadata, field table) without the field
// data, and the particles of one index range, so that each of R ranks reads about 1/R of a case
// (docs/distributed.md, "Start"). The whole file's CRC-32 is still checked, in slices: each
// reader checksums its slice of the file, and the slices' checksums combine (zlib's
// crc32_combine) into the whole file's, which must equal the stored one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "solver/io/frame.hpp"

namespace scree::io {

struct FrameLayout {
  Frame frame;  // header, metadata and the fields' names, types and counts; no field data
  std::vector<std::uint64_t> data_offsets;  // file offset of each field's data
  std::uint64_t checked_bytes = 0;          // bytes the CRC-32 covers (all but the trailer)
  std::uint32_t stored_checksum = 0;
};

// Reads the layout (checks the magic, the end marker and the field table; not the CRC). In
// frame.cpp, sharing the parser of the whole-file reader.
FrameLayout read_frame_layout(const std::string& path);

// The particles [first, first + count) of every per-particle field, and every table field whole.
Frame read_frame_range(const std::string& path, const FrameLayout& layout, std::uint64_t first,
                       std::uint64_t count);

// The CRC-32 of slice `slice` of `slice_count` equal slices of the checked bytes.
struct ChecksumSlice {
  std::uint32_t checksum = 0;
  std::uint64_t bytes = 0;
  bool failed = false;  // this reader could not read its slice or its particles
};
ChecksumSlice checksum_slice(const std::string& path, const FrameLayout& layout, int slice,
                             int slice_count);
// Throws FrameError naming the file unless the slices (in order) combine to the stored CRC-32.
void verify_checksum_slices(const std::string& path, const FrameLayout& layout,
                            const std::vector<ChecksumSlice>& slices);

// Every reader's slice, in reader order, given this reader's (a collective on several ranks).
using SliceGather = std::function<std::vector<ChecksumSlice>(const ChecksumSlice& mine)>;

// A gather through a sum over the readers (MPI_Allreduce): reader `reader` of `reader_count`
// puts its slice in its place of a zeroed table, `sum` adds every reader's table.
SliceGather gather_through_sum(int reader, int reader_count,
                               std::function<void(double* values, std::size_t count)> sum);

// Share `share` of `share_count` of a frame in one file: its particles
// [N share / share_count, N (share + 1) / share_count) and its tables, after the whole file's
// CRC-32 was checked together with the other readers. Every reader calls it (collective through
// `gather`); when one fails, all throw. `total_particles`, when given, receives the file's count.
Frame read_frame_share(const std::string& path, int share, int share_count,
                       const SliceGather& gather, std::uint64_t* total_particles = nullptr);

}  // namespace scree::io
