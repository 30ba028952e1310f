#include "geometry/mesh_import.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

namespace scree::geometry {
namespace {

std::runtime_error import_error(const std::string& path, const std::string& message) {
  return std::runtime_error("mesh file '" + path + "': " + message);
}

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// CRLF -> LF and lone CR -> LF over the whole buffer (text formats only).
std::string normalise_text_line_endings(const std::string& text) {
  std::string result;
  result.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r') {
      result.push_back('\n');
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      result.push_back(text[i]);
    }
  }
  return result;
}

bool is_binary_stl(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof(count));  // little-endian on x86
  const bool size_matches = bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count);
  return size_matches || bytes.compare(0, 5, "solid") != 0;
}

// Returns true and rewrites `bytes` when the file has CR or CRLF line endings that some of
// assimp's text parsers (PLY, OBJ) do not accept. Binary payloads are never touched: in a
// binary PLY only lone CRs of the header are turned into LFs (same length).
bool normalise_line_endings(const std::string& extension, std::string& bytes) {
  if (bytes.find('\r') == std::string::npos) return false;
  if (extension == "obj" || (extension == "stl" && !is_binary_stl(bytes))) {
    bytes = normalise_text_line_endings(bytes);
    return true;
  }
  if (extension == "ply") {
    const std::size_t header_end = bytes.find("end_header");
    if (header_end == std::string::npos) return false;
    const std::string header = bytes.substr(0, header_end);
    if (header.find("format ascii") != std::string::npos) {
      bytes = normalise_text_line_endings(bytes);
      return true;
    }
    bool changed = false;
    const std::size_t limit = std::min(bytes.size(), header_end + std::strlen("end_header") + 1);
    for (std::size_t i = 0; i < limit; ++i) {
      if (bytes[i] == '\r' && (i + 1 >= bytes.size() || bytes[i + 1] != '\n')) {
        bytes[i] = '\n';
        changed = true;
      }
    }
    return changed;
  }
  return false;
}

}  // namespace

double metres_per_unit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  throw std::invalid_argument("unknown length unit '" + unit + "': use m, cm or mm");
}

ImportedMesh import_mesh(const std::string& path, const ImportOptions& options) {
  const double scale_to_metres = metres_per_unit(options.unit);

  std::ifstream file(path, std::ios::binary);
  if (!file) throw import_error(path, "cannot be opened (does it exist? check the path)");
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (bytes.empty()) {
    throw import_error(path, "the file is empty (0 bytes); export the mesh again");
  }

  const std::string extension = lower_extension(path);
  ImportedMesh result;
  result.line_endings_normalised = normalise_line_endings(extension, bytes);

  Assimp::Importer importer;
  // Drop everything but positions so that aiProcess_JoinIdenticalVertices joins by position
  // (an STL repeats each corner with a different face normal).
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);
  const unsigned int flags = aiProcess_RemoveComponent | aiProcess_Triangulate |
                             aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                             aiProcess_ValidateDataStructure;
  const aiScene* scene =
      result.line_endings_normalised
          ? importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, extension.c_str())
          : importer.ReadFile(path, flags);
  const std::string point_cloud_advice =
      "Scree needs a closed triangle surface: reconstruct one (e.g. screened Poisson in MeshLab "
      "or CloudCompare) and export it as STL, PLY or OBJ";
  if (scene == nullptr &&
      std::string(importer.GetErrorString()).find("no faces") != std::string::npos) {
    // assimp's validation rejects meshes without faces: a point cloud.
    throw import_error(path, std::string("contains no triangles (assimp: ") +
                                 importer.GetErrorString() + "), a point cloud? " +
                                 point_cloud_advice);
  }
  if (scene == nullptr) {
    throw import_error(path, std::string("assimp cannot read it (") + importer.GetErrorString() +
                                 "); check that the file is a complete STL, OBJ or PLY");
  }

  // Merge all meshes, joining vertices at identical positions across meshes (assimp joins
  // within one mesh only).
  std::map<std::array<float, 3>, int> vertex_index;
  std::size_t point_count = 0;
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    ++result.source_meshes;
    result.source_vertices += source->mNumVertices;
    point_count += source->mNumVertices;
    std::vector<int> local_to_global(source->mNumVertices, -1);
    auto global_index = [&](unsigned int local) {
      if (local_to_global[local] >= 0) return local_to_global[local];
      const aiVector3D& v = source->mVertices[local];
      const std::array<float, 3> key{v.x, v.y, v.z};
      auto [entry, inserted] =
          vertex_index.emplace(key, static_cast<int>(result.mesh.vertices.size()));
      if (inserted) {
        result.mesh.vertices.push_back(scale_to_metres *
                                       Eigen::Vector3d(double(v.x), double(v.y), double(v.z)));
      }
      local_to_global[local] = entry->second;
      return entry->second;
    };
    for (unsigned int f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      if (face.mNumIndices != 3) {
        ++result.skipped_primitives;
        continue;
      }
      result.mesh.triangles.push_back({global_index(face.mIndices[0]),
                                       global_index(face.mIndices[1]),
                                       global_index(face.mIndices[2])});
    }
  }
  if (result.mesh.triangles.empty()) {
    throw import_error(path, "contains no triangles (" + std::to_string(point_count) +
                                 " vertices in " + std::to_string(result.source_meshes) +
                                 " meshes: a point cloud?); " + point_cloud_advice);
  }
  apply_placement(options.placement, result.mesh);
  return result;
}

}  // namespace scree::geometry
