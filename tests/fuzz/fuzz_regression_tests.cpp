// Inputs the fuzzers found that crashed a parser, each fed straight to the parser with the error
// it must now give (docs/reliability.md lists the findings). The files are also replayed by
// fuzz_corpus_tests.cpp from regressions/<target>/.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "solver/io/frame.hpp"

#if defined(SCREE_FUZZ_HAVE_MESH)
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_repair.hpp"
#endif

namespace {

namespace fs = std::filesystem;

// A regression input without the fuzz target's first byte (which picks an option, not data).
std::vector<std::uint8_t> regression_input(const std::string& target, const std::string& name) {
  const fs::path path = fs::path(SCREE_FUZZ_DIRECTORY) / "regressions" / target / name;
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
  REQUIRE(!bytes.empty());
  bytes.erase(bytes.begin());
  return bytes;
}

}  // namespace

TEST_CASE("A frame field whose byte count wraps the read position is refused as truncated",
          "[fuzz][regression]") {
  // A field of 2^61 - 1 float64 values claims 2^64 - 8 bytes (consistent with its count, and a
  // good CRC): position + size wrapped around, passed the bounds check and read before the data.
  const std::vector<std::uint8_t> bytes =
      regression_input("frame", "field_size_wraps_read_position.bin");
  REQUIRE_THROWS_WITH(scree::io::decode_frame(bytes, "wrapped.bin"),
                      Catch::Contains("wrapped.bin") && Catch::Contains("truncated"));
}

#if defined(SCREE_FUZZ_HAVE_MESH)
namespace {

// Writes a mesh regression input (its first byte picked the format) as `name` in the temp folder.
std::string write_mesh_input(const std::string& target, const std::string& input,
                             const std::string& name) {
  const std::vector<std::uint8_t> bytes = regression_input(target, input);
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

}  // namespace

TEST_CASE("A PLY header that crashed assimp is refused before assimp reads it",
          "[fuzz][regression]") {
  // assimp 5.2's PLY reader took this 403-byte file (a property line cut by binary bytes) to
  // SIGSEGV; scree-gencase check died with signal 11.
  const std::string path =
      write_mesh_input("mesh", "assimp_ply_header_segfault.bin", "scree_regression_crash.ply");
  REQUIRE_THROWS_WITH(scree::geometry::import_mesh(path),
                      Catch::Contains("scree_regression_crash.ply") &&
                          Catch::Contains("PLY header line 5") &&
                          Catch::Contains("is not a PLY header line"));
  fs::remove(path);
}

TEST_CASE("A PLY header that hung assimp is refused before assimp reads it", "[fuzz][regression]") {
  // This 147-byte file ("proferty", no end_header line) kept assimp 5.2 busy for minutes.
  const std::string path =
      write_mesh_input("mesh_import", "assimp_ply_header_hang.bin", "scree_regression_hang.ply");
  REQUIRE_THROWS_WITH(
      scree::geometry::import_mesh(path),
      Catch::Contains("scree_regression_hang.ply") && Catch::Contains("PLY header line 6"));
  fs::remove(path);
}

TEST_CASE("A face without corners is refused before assimp's triangulation aborts",
          "[fuzz][regression]") {
  // A damaged face line in an otherwise good ASCII PLY cube: assimp 5.2's triangulation hit an
  // ai_assert and aborted the process (SIGABRT).
  const std::string path =
      write_mesh_input("mesh_import", "assimp_triangulate_abort.bin", "scree_regression_abort.ply");
  REQUIRE_THROWS_WITH(scree::geometry::import_mesh(path),
                      Catch::Contains("scree_regression_abort.ply") &&
                          Catch::Contains("has no corners or a corner past the vertices"));
  fs::remove(path);
}

TEST_CASE("A file assimp takes for PLY must start with the line 'ply'", "[fuzz][regression]") {
  // "ply/" as the first line: assimp 5.2 still read it as PLY and ran past the 10 s limit.
  const std::string path =
      write_mesh_input("mesh_import", "assimp_ply_magic_hang.bin", "scree_regression_magic.ply");
  REQUIRE_THROWS_WITH(scree::geometry::import_mesh(path),
                      Catch::Contains("scree_regression_magic.ply") &&
                          Catch::Contains("must start with a line 'ply'"));
  fs::remove(path);
}

TEST_CASE("A mesh left without triangles by the repairs is refused before CGAL orients it",
          "[fuzz][regression]") {
  // 161 bytes of damaged OBJ whose two faces each repeat a vertex: the repairs removed both, and
  // CGAL's orient_to_bound_a_volume, given the empty (hence border-free, "closed") mesh, read the
  // orientation of a component that does not exist; scree-gencase check died with SIGSEGV.
  const std::string path =
      write_mesh_input("mesh", "cgal_orient_null_bit_vector.bin", "scree_regression_empty.obj");
  const scree::geometry::ImportedMesh imported = scree::geometry::import_mesh(path);
  const scree::geometry::RepairResult result =
      scree::geometry::check_and_repair_mesh(imported.mesh, path);
  CHECK_FALSE(result.report.usable);
  CHECK_FALSE(result.report.closed);
  CHECK(result.report.triangles_after == 0);
  CHECK_THAT(result.report.problem, Catch::Contains("is left after removing the degenerate ones") &&
                                        Catch::Contains("export it again"));
  REQUIRE_THROWS_WITH(scree::geometry::repair_mesh(imported.mesh, path),
                      Catch::Contains("scree_regression_empty.obj") &&
                          Catch::Contains("is left after removing the degenerate ones"));
  fs::remove(path);
}

TEST_CASE("A PLY element counting more items than the file has bytes is refused",
          "[fuzz][regression]") {
  const fs::path path = fs::temp_directory_path() / "scree_regression_count.ply";
  std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                         "property float y\nproperty float z\nend_header\n0 0 0\n";
  REQUIRE_THROWS_WITH(scree::geometry::import_mesh(path.string()),
                      Catch::Contains("element vertex counts 4000000000 items"));
  fs::remove(path);
}
#endif
