#include "solver/io/frame.hpp"

#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "solver/io/atomic_file.hpp"
#include "solver/io/frame_parts.hpp"
#include "solver/io/frame_range.hpp"

namespace scree::io {

namespace {

// Byte sinks for the little-endian layout of docs/formats.md. Scree only targets little-endian
// hosts (x86-64, aarch64); the magic check rejects files from anything else. Each sink keeps the
// running CRC-32 of what it received.
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  template <class T>
  void put(const T& value) {
    put_bytes(&value, sizeof(T));
  }
  void put_string(const std::string& text) {
    put<std::uint32_t>(static_cast<std::uint32_t>(text.size()));
    put_bytes(text.data(), text.size());
  }
  void put_bytes(const void* data, std::size_t size) {
    const auto* raw = static_cast<const std::uint8_t*>(data);
    // zlib takes uInt lengths: feed in chunks for fields above 4 GiB.
    const std::size_t chunk = std::size_t{1} << 30;
    for (std::size_t offset = 0; offset < size; offset += chunk) {
      crc_ = crc32(crc_, raw + offset, static_cast<uInt>(std::min(chunk, size - offset)));
    }
    consume(raw, size);
  }
  std::uint32_t checksum() const { return static_cast<std::uint32_t>(crc_); }

 protected:
  virtual void consume(const std::uint8_t* data, std::size_t size) = 0;

 private:
  uLong crc_ = crc32(0L, Z_NULL, 0);
};

class MemorySink final : public ByteSink {
 public:
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 protected:
  void consume(const std::uint8_t* data, std::size_t size) override {
    bytes_.insert(bytes_.end(), data, data + size);
  }

 private:
  std::vector<std::uint8_t> bytes_;
};

// Streams to an atomic file; small pieces are gathered, field data goes straight through, so a
// frame is never copied whole in memory.
class FileSink final : public ByteSink {
 public:
  explicit FileSink(AtomicFileWriter& writer) : writer_(writer) {}
  void flush() {
    if (!buffer_.empty()) writer_.write(buffer_.data(), buffer_.size());
    buffer_.clear();
  }

 protected:
  void consume(const std::uint8_t* data, std::size_t size) override {
    if (size >= 65536) {
      flush();
      writer_.write(data, size);
      return;
    }
    buffer_.insert(buffer_.end(), data, data + size);
    if (buffer_.size() >= 65536) flush();
  }

 private:
  AtomicFileWriter& writer_;
  std::vector<std::uint8_t> buffer_;
};

class ByteReader {
 public:
  ByteReader(const std::vector<std::uint8_t>& bytes, std::size_t end, std::string source)
      : bytes_(bytes), end_(end), source_(std::move(source)) {}
  template <class T>
  T get() {
    require(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + position_, sizeof(T));
    position_ += sizeof(T);
    return value;
  }
  std::string get_string() {
    const auto size = get<std::uint32_t>();
    require(size);
    std::string text(reinterpret_cast<const char*>(bytes_.data() + position_), size);
    position_ += size;
    return text;
  }
  void get_bytes(std::vector<std::uint8_t>& out, std::size_t size) {
    require(size);
    out.assign(bytes_.begin() + static_cast<std::ptrdiff_t>(position_),
               bytes_.begin() + static_cast<std::ptrdiff_t>(position_ + size));
    position_ += size;
  }

 private:
  void require(std::size_t size) const {
    // Not position_ + size > end_: a size near 2^64 from a damaged file would wrap around.
    if (size > end_ - position_) {
      throw FrameError("frame file '" + source_ +
                       "' is truncated (ends inside its header or data); it cannot be used");
    }
  }
  const std::vector<std::uint8_t>& bytes_;
  std::size_t end_;
  std::size_t position_ = 0;
  std::string source_;
};

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const std::size_t chunk = std::size_t{1} << 30;
  for (std::size_t offset = 0; offset < size; offset += chunk) {
    crc = crc32(crc, data + offset, static_cast<uInt>(std::min(chunk, size - offset)));
  }
  return static_cast<std::uint32_t>(crc);
}

// Header, metadata, fields, then the CRC-32 of all of it and the end marker.
void encode_frame_into(const Frame& frame, ByteSink& writer) {
  writer.put_bytes(kFrameMagic, sizeof(kFrameMagic));
  writer.put<std::uint32_t>(kFrameVersion);
  writer.put<std::uint32_t>(frame.dimensions);
  writer.put<std::uint64_t>(frame.step);
  writer.put<double>(frame.time);
  writer.put<double>(frame.time_step);
  writer.put<std::uint64_t>(frame.frame_index);
  writer.put<std::uint64_t>(frame.particle_count);
  writer.put<std::uint32_t>(static_cast<std::uint32_t>(frame.metadata.size()));
  for (const auto& [key, value] : frame.metadata) {
    writer.put_string(key);
    writer.put_string(value);
  }
  writer.put<std::uint32_t>(static_cast<std::uint32_t>(frame.fields.size()));
  for (const FrameField& field : frame.fields) {
    const std::uint64_t count = field.element_count(frame.particle_count);
    const std::size_t expected = count * field.components * field_type_bytes(field.type);
    if (field.bytes.size() != expected) {
      throw std::invalid_argument("frame field '" + field.name + "' holds " +
                                  std::to_string(field.bytes.size()) + " bytes, expected " +
                                  std::to_string(expected));
    }
    writer.put_string(field.name);
    writer.put<std::uint32_t>(static_cast<std::uint32_t>(field.type));
    writer.put<std::uint32_t>(field.components);
    writer.put<std::uint64_t>(count);
    writer.put<std::uint64_t>(field.bytes.size());
    writer.put_bytes(field.bytes.data(), field.bytes.size());
  }
  const std::uint32_t checksum = writer.checksum();
  writer.put<std::uint32_t>(checksum);
  writer.put_bytes(kFrameEndMagic, sizeof(kFrameEndMagic));
}

constexpr std::size_t kTrailerBytes = sizeof(std::uint32_t) + sizeof(kFrameEndMagic);

// Reads a frame file's header and field table from a stream without loading the field data
// (read_frame_layout): the data are skipped, their offsets kept.
class StreamReader {
 public:
  StreamReader(std::ifstream& stream, std::uint64_t end, std::string source)
      : stream_(stream), end_(end), source_(std::move(source)) {}
  template <class T>
  T get() {
    require(sizeof(T));
    T value;
    stream_.read(reinterpret_cast<char*>(&value), sizeof(T));
    advance(sizeof(T));
    return value;
  }
  std::string get_string() {
    const auto size = get<std::uint32_t>();
    require(size);
    std::string text(size, '\0');
    stream_.read(text.data(), size);
    advance(size);
    return text;
  }
  void skip(std::uint64_t size) {
    require(size);
    stream_.seekg(static_cast<std::streamoff>(size), std::ios::cur);
    advance(size);
  }
  std::uint64_t position() const { return position_; }

 private:
  void require(std::uint64_t size) const {
    if (size > end_ - position_) {
      throw FrameError("frame file '" + source_ +
                       "' is truncated (ends inside its header or data); it cannot be used");
    }
  }
  void advance(std::uint64_t size) {
    if (!stream_) throw FrameError("cannot read frame file '" + source_ + "'");
    position_ += size;
  }
  std::ifstream& stream_;
  std::uint64_t end_;
  std::uint64_t position_ = 0;
  std::string source_;
};

// The header, metadata and field table of a frame (after its magic, which the caller checked);
// `field_data(field, size)` takes each field's `size` data bytes (reads or skips them).
template <class Reader, class FieldData>
Frame parse_frame(Reader& reader, const std::string& source, FieldData&& field_data) {
  for (std::size_t i = 0; i < sizeof(kFrameMagic); ++i) reader.template get<char>();
  const auto version = reader.template get<std::uint32_t>();
  if (version < kOldestFrameVersion || version > kFrameVersion) {
    throw FrameError("frame file '" + source + "' has format version " + std::to_string(version) +
                     "; this build reads versions " + std::to_string(kOldestFrameVersion) + " to " +
                     std::to_string(kFrameVersion));
  }
  Frame frame;
  frame.dimensions = reader.template get<std::uint32_t>();
  frame.step = reader.template get<std::uint64_t>();
  frame.time = reader.template get<double>();
  frame.time_step = reader.template get<double>();
  frame.frame_index = reader.template get<std::uint64_t>();
  frame.particle_count = reader.template get<std::uint64_t>();
  const auto metadata_count = reader.template get<std::uint32_t>();
  for (std::uint32_t i = 0; i < metadata_count; ++i) {
    std::string key = reader.get_string();
    frame.metadata[key] = reader.get_string();
  }
  const auto field_count = reader.template get<std::uint32_t>();
  for (std::uint32_t i = 0; i < field_count; ++i) {
    FrameField field;
    field.name = reader.get_string();
    field.type = static_cast<FieldType>(reader.template get<std::uint32_t>());
    if (field_type_bytes(field.type) == 0) {
      throw FrameError("frame file '" + source + "' field '" + field.name + "' has unknown type");
    }
    field.components = reader.template get<std::uint32_t>();
    std::uint64_t count = frame.particle_count;
    if (version >= 2) count = reader.template get<std::uint64_t>();
    if (count != frame.particle_count) field.count = count;
    const auto size = reader.template get<std::uint64_t>();
    // Checked without overflow: count * components * type size == size.
    const std::uint64_t element_bytes =
        static_cast<std::uint64_t>(field.components) * field_type_bytes(field.type);
    if (element_bytes == 0 || size % element_bytes != 0 || size / element_bytes != count) {
      throw FrameError("frame file '" + source + "' field '" + field.name +
                       "' size does not match its element count");
    }
    field_data(field, size);
    frame.fields.push_back(std::move(field));
  }
  return frame;
}

}  // namespace

std::size_t field_type_bytes(FieldType type) {
  switch (type) {
    case FieldType::float32:
      return 4;
    case FieldType::float64:
      return 8;
    case FieldType::uint32:
      return 4;
    case FieldType::uint8:
      return 1;
  }
  return 0;
}

const char* field_type_name(FieldType type) {
  switch (type) {
    case FieldType::float32:
      return "float32";
    case FieldType::float64:
      return "float64";
    case FieldType::uint32:
      return "uint32";
    case FieldType::uint8:
      return "uint8";
  }
  return "unknown";
}

bool Frame::has_field(const std::string& name) const {
  for (const FrameField& candidate : fields)
    if (candidate.name == name) return true;
  return false;
}

const FrameField& Frame::field(const std::string& name) const {
  for (const FrameField& candidate : fields)
    if (candidate.name == name) return candidate;
  throw FrameError("frame has no field '" + name + "'");
}

std::string Frame::metadata_value(const std::string& key, const std::string& fallback) const {
  const auto found = metadata.find(key);
  return found == metadata.end() ? fallback : found->second;
}

std::vector<std::uint8_t> encode_frame(const Frame& frame) {
  MemorySink sink;
  encode_frame_into(frame, sink);
  return std::move(sink.bytes());
}

Frame decode_frame(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  if (bytes.size() < sizeof(kFrameMagic) + kTrailerBytes ||
      std::memcmp(bytes.data(), kFrameMagic, sizeof(kFrameMagic)) != 0) {
    throw FrameError("'" + source + "' is not a Scree frame file (bad magic or too short)");
  }
  if (std::memcmp(bytes.data() + bytes.size() - sizeof(kFrameEndMagic), kFrameEndMagic,
                  sizeof(kFrameEndMagic)) != 0) {
    throw FrameError("frame file '" + source +
                     "' is truncated (no end marker): it was not written completely");
  }
  const std::size_t body = bytes.size() - kTrailerBytes;
  std::uint32_t stored_checksum;
  std::memcpy(&stored_checksum, bytes.data() + body, sizeof(stored_checksum));
  if (crc32_of(bytes.data(), body) != stored_checksum) {
    throw FrameError("frame file '" + source + "' is damaged (CRC-32 mismatch)");
  }
  ByteReader reader(bytes, body, source);
  return parse_frame(reader, source, [&](FrameField& field, std::uint64_t size) {
    reader.get_bytes(field.bytes, size);
  });
}

FrameLayout read_frame_layout(const std::string& path) {
  std::ifstream stream(path, std::ios::binary | std::ios::ate);
  if (!stream) throw FrameError("cannot open frame file '" + path + "'");
  const auto size = static_cast<std::uint64_t>(stream.tellg());
  char magic[sizeof(kFrameMagic)] = {};
  char end_magic[sizeof(kFrameEndMagic)] = {};
  FrameLayout layout;
  if (size >= sizeof(kFrameMagic) + kTrailerBytes) {
    stream.seekg(0);
    stream.read(magic, sizeof(magic));
    stream.seekg(static_cast<std::streamoff>(size - kTrailerBytes));
    stream.read(reinterpret_cast<char*>(&layout.stored_checksum), sizeof(layout.stored_checksum));
    stream.read(end_magic, sizeof(end_magic));
  }
  if (!stream || size < sizeof(kFrameMagic) + kTrailerBytes ||
      std::memcmp(magic, kFrameMagic, sizeof(kFrameMagic)) != 0) {
    throw FrameError("'" + path + "' is not a Scree frame file (bad magic or too short)");
  }
  if (std::memcmp(end_magic, kFrameEndMagic, sizeof(kFrameEndMagic)) != 0) {
    throw FrameError("frame file '" + path +
                     "' is truncated (no end marker): it was not written completely");
  }
  layout.checked_bytes = size - kTrailerBytes;
  stream.seekg(0);
  StreamReader reader(stream, layout.checked_bytes, path);
  layout.frame = parse_frame(reader, path, [&](FrameField&, std::uint64_t field_size) {
    layout.data_offsets.push_back(reader.position());
    reader.skip(field_size);
  });
  return layout;
}

void write_frame(const std::string& path, const Frame& frame) {
  AtomicFileWriter writer(path);
  FileSink sink(writer);
  encode_frame_into(frame, sink);
  sink.flush();
  writer.commit();
}

Frame read_frame(const std::string& path) {
  Frame frame = read_frame_file(path);
  // A frame written in parts by several ranks (frame_parts.hpp): the parts, merged.
  if (is_frame_manifest(frame)) return merge_frame_parts(frame, path);
  return frame;
}

Frame read_frame_file(const std::string& path) {
  std::ifstream stream(path, std::ios::binary | std::ios::ate);
  if (!stream) throw FrameError("cannot open frame file '" + path + "'");
  const std::streamsize size = stream.tellg();
  stream.seekg(0);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (size > 0 && !stream.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw FrameError("cannot read frame file '" + path + "'");
  }
  return decode_frame(bytes, path);
}

std::string frame_file_name(std::uint64_t frame_index) {
  std::ostringstream name;
  name << "frame_" << std::setw(6) << std::setfill('0') << frame_index << ".bin";
  return name.str();
}

}  // namespace scree::io
