#include "solver/io/frame_parts.hpp"

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace scree::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPartsKey = "parts";
constexpr const char* kPartKey = "part";
constexpr const char* kWriteKey = "write_id";
constexpr const char* kPartCountsKey = "part_particles";

fs::path parts_folder(const std::string& frame_path) {
  fs::path folder(frame_path);
  folder.replace_extension(".parts");
  return folder;
}

std::string part_file_name(int part) {
  std::ostringstream name;
  name << "part_" << std::setw(4) << std::setfill('0') << part << ".bin";
  return name.str();
}

std::uint64_t to_count(const std::string& text, const std::string& what,
                       const std::string& source) {
  try {
    std::size_t used = 0;
    const std::uint64_t value = std::stoull(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw FrameError("frame file '" + source + "': " + what + " '" + text + "' is not a count");
}

}  // namespace

std::string frame_part_path(const std::string& frame_path, int part) {
  return (parts_folder(frame_path) / part_file_name(part)).string();
}

void write_frame_part(const std::string& frame_path, int part, const std::string& write_id,
                      const Frame& frame) {
  Frame piece;
  piece.step = frame.step;
  piece.time = frame.time;
  piece.time_step = frame.time_step;
  piece.frame_index = frame.frame_index;
  piece.particle_count = frame.particle_count;
  piece.dimensions = frame.dimensions;
  piece.metadata[kPartKey] = std::to_string(part);
  piece.metadata[kWriteKey] = write_id;
  for (const FrameField& field : frame.fields) {
    if (field.count == kPerParticle) piece.fields.push_back(field);
  }
  std::error_code error;
  fs::create_directories(parts_folder(frame_path), error);
  if (error) {
    throw std::runtime_error("cannot create folder '" + parts_folder(frame_path).string() +
                             "' for the frame's parts: " + error.message());
  }
  write_frame(frame_part_path(frame_path, part), piece);
}

void write_frame_manifest(const std::string& frame_path, const std::string& write_id,
                          const std::vector<std::uint64_t>& part_counts, const Frame& frame) {
  Frame manifest = frame;
  manifest.particle_count = 0;
  manifest.fields.clear();
  for (const FrameField& field : frame.fields) {
    if (field.count != kPerParticle) manifest.fields.push_back(field);
  }
  std::string counts;
  for (std::size_t r = 0; r < part_counts.size(); ++r)
    counts += (r > 0 ? " " : "") + std::to_string(part_counts[r]);
  manifest.metadata[kPartsKey] = std::to_string(part_counts.size());
  manifest.metadata[kWriteKey] = write_id;
  manifest.metadata[kPartCountsKey] = counts;
  write_frame(frame_path, manifest);
  // Parts of an earlier write of this frame on more ranks (after a restart) are not named by
  // this manifest: remove them.
  std::error_code ignored;
  for (int part = static_cast<int>(part_counts.size());; ++part) {
    if (!fs::remove(frame_part_path(frame_path, part), ignored)) break;
  }
}

bool is_frame_manifest(const Frame& frame) {
  return frame.metadata.count(kPartsKey) != 0;
}

std::uint64_t frame_part_count(const Frame& manifest, const std::string& frame_path) {
  return to_count(manifest.metadata_value(kPartsKey), "part count", frame_path);
}

Frame merge_frame_parts(const Frame& manifest, const std::string& frame_path) {
  std::vector<std::uint64_t> all(frame_part_count(manifest, frame_path));
  for (std::uint64_t part = 0; part < all.size(); ++part) all[part] = part;
  return merge_selected_frame_parts(manifest, frame_path, all);
}

Frame merge_selected_frame_parts(const Frame& manifest, const std::string& frame_path,
                                 const std::vector<std::uint64_t>& selected) {
  const std::uint64_t parts = frame_part_count(manifest, frame_path);
  const std::string write_id = manifest.metadata_value(kWriteKey);
  std::istringstream count_list(manifest.metadata_value(kPartCountsKey));
  std::vector<std::uint64_t> counts;
  for (std::string count; count_list >> count;)
    counts.push_back(to_count(count, "part particle count", frame_path));
  if (parts == 0 || counts.size() != parts) {
    throw FrameError("frame file '" + frame_path + "' names " + std::to_string(parts) +
                     " parts but lists " + std::to_string(counts.size()) + " particle counts");
  }
  Frame merged = manifest;
  merged.metadata.erase(kPartsKey);
  merged.metadata.erase(kWriteKey);
  merged.metadata.erase(kPartCountsKey);
  merged.fields.clear();
  std::vector<FrameField> particle_fields;
  bool first_part = true;
  for (const std::uint64_t part : selected) {
    if (part >= parts) {
      throw FrameError("frame file '" + frame_path + "' has " + std::to_string(parts) +
                       " parts, no part " + std::to_string(part));
    }
    const std::string path = frame_part_path(frame_path, static_cast<int>(part));
    if (!fs::exists(path)) {
      throw FrameError("frame file '" + frame_path + "': its part '" + path +
                       "' is missing (copy the whole frames folder with its .parts folders)");
    }
    const Frame piece = read_frame(path);
    if (piece.metadata_value(kWriteKey) != write_id || piece.particle_count != counts[part] ||
        piece.step != manifest.step) {
      throw FrameError("frame part '" + path + "' belongs to another write of frame " +
                       std::to_string(manifest.frame_index) + " (write id, step or particle " +
                       "count differ from '" + frame_path + "'): the frame is incomplete");
    }
    if (first_part) {
      for (const FrameField& field : piece.fields) {
        FrameField empty = field;
        empty.bytes.clear();
        particle_fields.push_back(std::move(empty));
      }
      first_part = false;
    }
    if (piece.fields.size() != particle_fields.size()) {
      throw FrameError("frame part '" + path + "' has other fields than the first part read");
    }
    for (std::size_t f = 0; f < piece.fields.size(); ++f) {
      const FrameField& field = piece.fields[f];
      FrameField& target = particle_fields[f];
      if (field.name != target.name || field.type != target.type ||
          field.components != target.components) {
        throw FrameError("frame part '" + path + "' field '" + field.name +
                         "' differs from the first part read");
      }
      target.bytes.insert(target.bytes.end(), field.bytes.begin(), field.bytes.end());
    }
    merged.particle_count += piece.particle_count;
  }
  merged.fields = std::move(particle_fields);
  for (const FrameField& field : manifest.fields) merged.fields.push_back(field);
  return merged;
}

}  // namespace scree::io
