#include "geometry/mesh_export.hpp"

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace scree::geometry {
namespace {

std::ofstream open_output(const std::string& path) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot write mesh file '" + path + "'");
  file << std::setprecision(17);
  return file;
}

void finish(std::ofstream& file, const std::string& path) {
  file.close();
  if (!file) throw std::runtime_error("error while writing mesh file '" + path + "'");
}

Eigen::Vector3d unit_normal(const Mesh& mesh, const Triangle& t) {
  const Eigen::Vector3d n =
      (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

template <typename T>
void write_binary(std::ofstream& file, T value) {
  file.write(reinterpret_cast<const char*>(&value), sizeof(T));  // little-endian on x86
}

}  // namespace

void write_stl_ascii(const std::string& path, const Mesh& mesh, const std::string& eol) {
  std::ofstream file = open_output(path);
  file << "solid scree" << eol;
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d n = unit_normal(mesh, t);
    file << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << eol << "    outer loop"
         << eol;
    for (int corner = 0; corner < 3; ++corner) {
      const Eigen::Vector3d& v = mesh.vertices[t[corner]];
      file << "      vertex " << v.x() << ' ' << v.y() << ' ' << v.z() << eol;
    }
    file << "    endloop" << eol << "  endfacet" << eol;
  }
  file << "endsolid scree" << eol;
  finish(file, path);
}

void write_stl_binary(const std::string& path, const Mesh& mesh) {
  std::ofstream file = open_output(path);
  char header[80] = "binary STL written by scree";
  file.write(header, sizeof(header));
  write_binary<std::uint32_t>(file, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d n = unit_normal(mesh, t);
    for (int k = 0; k < 3; ++k) write_binary<float>(file, static_cast<float>(n[k]));
    for (int corner = 0; corner < 3; ++corner) {
      for (int k = 0; k < 3; ++k) {
        write_binary<float>(file, static_cast<float>(mesh.vertices[t[corner]][k]));
      }
    }
    write_binary<std::uint16_t>(file, 0);
  }
  finish(file, path);
}

void write_obj(const std::string& path, const Mesh& mesh, const std::string& eol) {
  std::ofstream file = open_output(path);
  file << "# written by scree" << eol;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    file << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << eol;
  }
  for (const Triangle& t : mesh.triangles) {
    file << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << eol;
  }
  finish(file, path);
}

namespace {
std::string ply_header(const Mesh& mesh, const std::string& format, const std::string& eol,
                       const std::string& coordinate_type) {
  std::ostringstream header;
  header << "ply" << eol << "format " << format << " 1.0" << eol << "comment written by scree"
         << eol << "element vertex " << mesh.vertices.size() << eol << "property "
         << coordinate_type << " x" << eol << "property " << coordinate_type << " y" << eol
         << "property " << coordinate_type << " z" << eol << "element face "
         << mesh.triangles.size() << eol << "property list uchar int vertex_indices" << eol
         << "end_header" << eol;
  return header.str();
}
}  // namespace

void write_ply_ascii(const std::string& path, const Mesh& mesh, const std::string& eol) {
  std::ofstream file = open_output(path);
  file << ply_header(mesh, "ascii", eol, "double");
  for (const Eigen::Vector3d& v : mesh.vertices) {
    file << v.x() << ' ' << v.y() << ' ' << v.z() << eol;
  }
  for (const Triangle& t : mesh.triangles) {
    file << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << eol;
  }
  finish(file, path);
}

void write_ply_binary(const std::string& path, const Mesh& mesh, const std::string& eol) {
  std::ofstream file = open_output(path);
  file << ply_header(mesh, "binary_little_endian", eol, "float");
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) write_binary<float>(file, static_cast<float>(v[k]));
  }
  for (const Triangle& t : mesh.triangles) {
    write_binary<std::uint8_t>(file, 3);
    for (int corner = 0; corner < 3; ++corner) write_binary<std::int32_t>(file, t[corner]);
  }
  finish(file, path);
}

}  // namespace scree::geometry
