// The Scree frame file: one snapshot of all particles (docs/formats.md, "Frame file").
// Versioned, little-endian, self-describing (a table of named fields), CRC-32 checked, written
// atomically. The initial particles of a case and every solver output are frames.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace scree::io {

inline constexpr char kFrameMagic[8] = {'S', 'C', 'R', 'E', 'E', 'F', 'R', 'M'};
inline constexpr char kFrameEndMagic[8] = {'S', 'C', 'R', 'E', 'E', 'E', 'N', 'D'};
inline constexpr std::uint32_t kFrameVersion = 2;  // 2: per-field element counts (tables)
inline constexpr std::uint32_t kOldestFrameVersion = 1;

enum class FieldType : std::uint32_t { float32 = 1, float64 = 2, uint32 = 3, uint8 = 4 };

std::size_t field_type_bytes(FieldType type);
const char* field_type_name(FieldType type);

template <class T>
FieldType field_type_of();
template <>
inline FieldType field_type_of<float>() {
  return FieldType::float32;
}
template <>
inline FieldType field_type_of<double>() {
  return FieldType::float64;
}
template <>
inline FieldType field_type_of<std::uint32_t>() {
  return FieldType::uint32;
}
template <>
inline FieldType field_type_of<std::uint8_t>() {
  return FieldType::uint8;
}

// One value array. Particle fields hold one element (of `components` values) per particle; table
// fields ("body.centre", "contact.partner", ...) hold `count` elements of their own (a frame
// carries the rigid bodies' state beside the particles).
inline constexpr std::uint64_t kPerParticle = ~std::uint64_t{0};

struct FrameField {
  std::string name;
  FieldType type = FieldType::float32;
  std::uint32_t components = 1;
  std::uint64_t count = kPerParticle;  // elements; kPerParticle: one per particle
  std::vector<std::uint8_t> bytes;

  std::uint64_t element_count(std::uint64_t particle_count) const {
    return count == kPerParticle ? particle_count : count;
  }
};

// Error raised for a damaged, truncated or foreign frame file; the message names the file.
class FrameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Frame {
  std::uint64_t step = 0;
  double time = 0.0;
  double time_step = 0.0;
  std::uint64_t frame_index = 0;
  std::uint64_t particle_count = 0;
  std::uint32_t dimensions = 3;
  std::map<std::string, std::string> metadata;  // free key=value pairs (restart counters, ...)
  std::vector<FrameField> fields;

  bool has_field(const std::string& name) const;
  const FrameField& field(const std::string& name) const;

  // Adds a field of `components` values per particle; values.size() == particle_count*components.
  template <class T>
  void add_field(const std::string& name, std::uint32_t components, const std::vector<T>& values) {
    if (values.size() != particle_count * components) {
      throw std::invalid_argument("frame field '" + name + "' has " +
                                  std::to_string(values.size()) + " values, expected " +
                                  std::to_string(particle_count * components));
    }
    FrameField added;
    added.name = name;
    added.type = field_type_of<T>();
    added.components = components;
    added.bytes.resize(values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(added.bytes.data(), values.data(), added.bytes.size());
    fields.push_back(std::move(added));
  }

  // Adds a table field of `count` elements of `components` values.
  template <class T>
  void add_table_field(const std::string& name, std::uint32_t components, std::uint64_t count,
                       const std::vector<T>& values) {
    if (values.size() != count * components) {
      throw std::invalid_argument("frame table field '" + name + "' has " +
                                  std::to_string(values.size()) + " values, expected " +
                                  std::to_string(count * components));
    }
    FrameField added;
    added.name = name;
    added.type = field_type_of<T>();
    added.components = components;
    added.count = count;
    added.bytes.resize(values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(added.bytes.data(), values.data(), added.bytes.size());
    fields.push_back(std::move(added));
  }

  // Copies a field out (particle or table field), checking type and component count.
  template <class T>
  std::vector<T> get_field(const std::string& name, std::uint32_t components) const {
    const FrameField& found = field(name);
    if (found.type != field_type_of<T>() || found.components != components) {
      throw FrameError("frame field '" + name + "' is " + field_type_name(found.type) + " x" +
                       std::to_string(found.components) + ", expected " +
                       field_type_name(field_type_of<T>()) + " x" + std::to_string(components));
    }
    std::vector<T> values(found.element_count(particle_count) * components);
    if (!values.empty()) std::memcpy(values.data(), found.bytes.data(), found.bytes.size());
    return values;
  }

  std::string metadata_value(const std::string& key, const std::string& fallback = "") const;
};

// Serialises a frame to bytes (header, field table, metadata, data, CRC-32 trailer).
std::vector<std::uint8_t> encode_frame(const Frame& frame);
// Parses and verifies bytes; `source` names the file in error messages.
Frame decode_frame(const std::vector<std::uint8_t>& bytes, const std::string& source);

void write_frame(const std::string& path, const Frame& frame);  // atomic
// The frame at `path`; a manifest of a frame in parts (frame_parts.hpp) comes with its parts
// merged.
Frame read_frame(const std::string& path);
// The one file at `path`, decoded: a manifest stays a manifest.
Frame read_frame_file(const std::string& path);

// "frame_000042.bin"
std::string frame_file_name(std::uint64_t frame_index);

}  // namespace scree::io
