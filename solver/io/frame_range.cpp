#include "solver/io/frame_range.hpp"

#include <zlib.h>

#include <algorithm>
#include <fstream>

namespace scree::io {

namespace {

std::ifstream open_frame(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw FrameError("cannot open frame file '" + path + "'");
  return stream;
}

void read_at(std::ifstream& stream, std::uint64_t offset, std::uint8_t* data, std::uint64_t size,
             const std::string& path) {
  stream.seekg(static_cast<std::streamoff>(offset));
  if (size > 0 && !stream.read(reinterpret_cast<char*>(data), static_cast<std::streamsize>(size)))
    throw FrameError("cannot read frame file '" + path + "'");
}

// [total * part / parts, total * (part + 1) / parts): equal slices, the last ones a little longer.
std::uint64_t slice_begin(std::uint64_t total, int part, int parts) {
  return static_cast<std::uint64_t>(static_cast<unsigned __int128>(total) *
                                    static_cast<unsigned>(part) / static_cast<unsigned>(parts));
}

}  // namespace

Frame read_frame_range(const std::string& path, const FrameLayout& layout, std::uint64_t first,
                       std::uint64_t count) {
  const std::uint64_t total = layout.frame.particle_count;
  if (first > total || count > total - first) {
    throw std::invalid_argument("frame file '" + path + "': particles [" + std::to_string(first) +
                                ", " + std::to_string(first + count) + ") asked of " +
                                std::to_string(total));
  }
  std::ifstream stream = open_frame(path);
  Frame frame = layout.frame;
  frame.particle_count = count;
  for (std::size_t f = 0; f < frame.fields.size(); ++f) {
    FrameField& field = frame.fields[f];
    const std::uint64_t element_bytes =
        static_cast<std::uint64_t>(field.components) * field_type_bytes(field.type);
    const bool per_particle = field.count == kPerParticle;
    const std::uint64_t offset =
        layout.data_offsets[f] + (per_particle ? first * element_bytes : 0);
    const std::uint64_t elements = per_particle ? count : field.count;
    field.bytes.resize(elements * element_bytes);
    read_at(stream, offset, field.bytes.data(), field.bytes.size(), path);
  }
  return frame;
}

ChecksumSlice checksum_slice(const std::string& path, const FrameLayout& layout, int slice,
                             int slice_count) {
  const std::uint64_t begin = slice_begin(layout.checked_bytes, slice, slice_count);
  const std::uint64_t end = slice_begin(layout.checked_bytes, slice + 1, slice_count);
  std::ifstream stream = open_frame(path);
  std::vector<std::uint8_t> buffer(std::min<std::uint64_t>(end - begin, 16u << 20));
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::uint64_t offset = begin; offset < end; offset += buffer.size()) {
    const std::uint64_t size = std::min<std::uint64_t>(buffer.size(), end - offset);
    read_at(stream, offset, buffer.data(), size, path);
    crc = crc32(crc, buffer.data(), static_cast<uInt>(size));
  }
  return {static_cast<std::uint32_t>(crc), end - begin, false};
}

void verify_checksum_slices(const std::string& path, const FrameLayout& layout,
                            const std::vector<ChecksumSlice>& slices) {
  uLong crc = crc32(0L, Z_NULL, 0);
  std::uint64_t covered = 0;
  for (const ChecksumSlice& slice : slices) {
    crc = crc32_combine(crc, slice.checksum, static_cast<z_off_t>(slice.bytes));
    covered += slice.bytes;
  }
  if (covered != layout.checked_bytes || static_cast<std::uint32_t>(crc) != layout.stored_checksum)
    throw FrameError("frame file '" + path + "' is damaged (CRC-32 mismatch)");
}

SliceGather gather_through_sum(int reader, int reader_count,
                               std::function<void(double* values, std::size_t count)> sum) {
  return [reader, reader_count, sum = std::move(sum)](const ChecksumSlice& mine) {
    // A CRC-32 and a byte count below 2^53 are exact in a double.
    std::vector<double> table(3 * static_cast<std::size_t>(reader_count), 0.0);
    table[3 * reader] = mine.checksum;
    table[3 * reader + 1] = static_cast<double>(mine.bytes);
    table[3 * reader + 2] = mine.failed ? 1.0 : 0.0;
    sum(table.data(), table.size());
    std::vector<ChecksumSlice> slices(reader_count);
    for (int i = 0; i < reader_count; ++i) {
      slices[i].checksum = static_cast<std::uint32_t>(table[3 * i]);
      slices[i].bytes = static_cast<std::uint64_t>(table[3 * i + 1]);
      slices[i].failed = table[3 * i + 2] != 0.0;
    }
    return slices;
  };
}

Frame read_frame_share(const std::string& path, int share, int share_count,
                       const SliceGather& gather, std::uint64_t* total_particles) {
  // Every reader reaches the gather, even one that failed, so that none waits for it.
  Frame frame;
  FrameLayout layout;
  ChecksumSlice mine;
  std::string failure;
  try {
    layout = read_frame_layout(path);
    const std::uint64_t total = layout.frame.particle_count;
    const std::uint64_t first = slice_begin(total, share, share_count);
    frame =
        read_frame_range(path, layout, first, slice_begin(total, share + 1, share_count) - first);
    mine = checksum_slice(path, layout, share, share_count);
  } catch (const std::exception& error) {
    failure = error.what();
    mine.failed = true;
  }
  const std::vector<ChecksumSlice> slices = gather(mine);
  if (!failure.empty()) throw FrameError(failure);
  for (const ChecksumSlice& slice : slices) {
    if (slice.failed) {
      throw FrameError("frame file '" + path +
                       "' could not be read by another rank (see its message)");
    }
  }
  verify_checksum_slices(path, layout, slices);
  if (total_particles) *total_particles = layout.frame.particle_count;
  return frame;
}

}  // namespace scree::io
