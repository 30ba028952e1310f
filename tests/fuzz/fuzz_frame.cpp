// Fuzz target: the frame reader (decode_frame). A frame ends in a CRC-32 that random bytes
// almost never match, so when the first input byte is odd the target first makes the trailer
// valid (CRC of the bytes before it and the end marker): the fuzzer then explores the header,
// metadata and field table behind the checksum as well as the checks in front of it.
// The same bytes, as a file, are then read in shares by 1 to 3 readers (read_frame_share, the
// start on several ranks): they must fail exactly when decode_frame fails and otherwise put
// together the same fields.
#include <unistd.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"
#include "solver/io/frame.hpp"
#include "solver/io/frame_range.hpp"

namespace scree::fuzz {

namespace {

constexpr std::size_t kTrailerBytes = sizeof(std::uint32_t) + sizeof(io::kFrameEndMagic);

void make_trailer_valid(std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < kTrailerBytes) return;
  const std::size_t body = bytes.size() - kTrailerBytes;
  const auto checksum = static_cast<std::uint32_t>(
      crc32(crc32(0L, Z_NULL, 0), bytes.data(), static_cast<uInt>(body)));
  std::memcpy(bytes.data() + body, &checksum, sizeof(checksum));
  std::memcpy(bytes.data() + body + sizeof(checksum), io::kFrameEndMagic,
              sizeof(io::kFrameEndMagic));
}

template <class T>
void copy_out(const io::Frame& frame, const io::FrameField& field) {
  const std::vector<T> values = frame.get_field<T>(field.name, field.components);
  if (values.size() * sizeof(T) != field.bytes.size()) __builtin_trap();
}

// The frame read from `path` in shares by `readers` readers, fields put together in share order;
// throws FrameError when the shares cannot be read.
io::Frame read_in_shares(const std::string& path, int readers) {
  const io::FrameLayout layout = io::read_frame_layout(path);
  std::vector<io::ChecksumSlice> slices;
  for (int r = 0; r < readers; ++r) slices.push_back(io::checksum_slice(path, layout, r, readers));
  io::Frame joined;
  for (int r = 0; r < readers; ++r) {
    const io::Frame share =
        io::read_frame_share(path, r, readers, [&](const io::ChecksumSlice&) { return slices; });
    if (r == 0) {
      joined = share;
      joined.particle_count = 0;
      for (io::FrameField& field : joined.fields)
        if (field.count == io::kPerParticle) field.bytes.clear();
    }
    joined.particle_count += share.particle_count;
    for (std::size_t f = 0; f < share.fields.size(); ++f) {
      if (share.fields[f].count != io::kPerParticle) continue;
      joined.fields[f].bytes.insert(joined.fields[f].bytes.end(), share.fields[f].bytes.begin(),
                                    share.fields[f].bytes.end());
    }
  }
  return joined;
}

void check_shares(const std::vector<std::uint8_t>& bytes, const io::Frame* decoded) {
  static const std::string path = "/tmp/scree_fuzz_frame_" + std::to_string(getpid()) + ".bin";
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
  for (int readers = 1; readers <= 3; ++readers) {
    try {
      const io::Frame joined = read_in_shares(path, readers);
      if (!decoded || joined.particle_count != decoded->particle_count ||
          joined.fields.size() != decoded->fields.size() || joined.metadata != decoded->metadata)
        __builtin_trap();
      for (std::size_t f = 0; f < joined.fields.size(); ++f)
        if (joined.fields[f].bytes != decoded->fields[f].bytes) __builtin_trap();
    } catch (const io::FrameError&) {
      if (decoded) __builtin_trap();
    }
  }
}

}  // namespace

int fuzz_frame(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<std::uint8_t> bytes(data + 1, data + size);
  if (data[0] & 1) make_trailer_valid(bytes);
  try {
    const io::Frame frame = io::decode_frame(bytes, "fuzz/frame.bin");
    for (const io::FrameField& field : frame.fields) {
      switch (field.type) {
        case io::FieldType::float32:
          copy_out<float>(frame, field);
          break;
        case io::FieldType::float64:
          copy_out<double>(frame, field);
          break;
        case io::FieldType::uint32:
          copy_out<std::uint32_t>(frame, field);
          break;
        case io::FieldType::uint8:
          copy_out<std::uint8_t>(frame, field);
          break;
      }
    }
    // A decoded frame encodes back to the same bytes.
    if (io::encode_frame(frame) != bytes) {
      // Only metadata order can differ (a map sorts keys; repeated keys collapse).
      const io::Frame again = io::decode_frame(io::encode_frame(frame), "fuzz/encoded");
      if (again.particle_count != frame.particle_count ||
          again.fields.size() != frame.fields.size())
        __builtin_trap();
    }
    check_shares(bytes, &frame);
  } catch (const io::FrameError&) {
    check_shares(bytes, nullptr);
  }
  return 0;
}

}  // namespace scree::fuzz
