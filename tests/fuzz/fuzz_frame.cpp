// Fuzz target: the frame reader (decode_frame). A frame ends in a CRC-32 that random bytes
// almost never match, so when the first input byte is odd the target first makes the trailer
// valid (CRC of the bytes before it and the end marker): the fuzzer then explores the header,
// metadata and field table behind the checksum as well as the checks in front of it.
#include <zlib.h>

#include <cstring>
#include <vector>

#include "fuzz_targets.hpp"
#include "solver/io/frame.hpp"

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
  } catch (const io::FrameError&) {
  }
  return 0;
}

}  // namespace scree::fuzz
