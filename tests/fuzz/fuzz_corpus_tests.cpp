// Replays the fuzz corpus (corpus/<target>/: seeds and what libFuzzer kept) and the inputs that
// once crashed (regressions/<target>/) through the fuzz targets, in the ordinary build: a parser
// change that brings a crash back fails here, without clang or libFuzzer.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

namespace {

namespace fs = std::filesystem;

using FuzzFunction = int (*)(const std::uint8_t*, std::size_t);

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Feeds every file of corpus/<name>/ and regressions/<name>/; returns how many.
std::size_t replay(const std::string& name, FuzzFunction function) {
  std::size_t inputs = 0;
  for (const char* folder : {"corpus", "regressions"}) {
    const fs::path directory = fs::path(SCREE_FUZZ_DIRECTORY) / folder / name;
    if (!fs::is_directory(directory)) continue;
    for (const auto& entry : fs::directory_iterator(directory)) {
      if (!entry.is_regular_file()) continue;
      const std::vector<std::uint8_t> bytes = read_bytes(entry.path());
      INFO("input " << entry.path().string());
      CHECK(function(bytes.data(), bytes.size()) == 0);
      ++inputs;
    }
  }
  return inputs;
}

}  // namespace

TEST_CASE("The fuzz corpus replays through every target without a crash", "[fuzz]") {
  struct Target {
    const char* name;
    FuzzFunction function;
  };
  std::vector<Target> targets = {
    {"case_parameters", scree::fuzz::fuzz_case_parameters},
    {"body_table", scree::fuzz::fuzz_body_table},
    {"material_table", scree::fuzz::fuzz_material_table},
    {"frame", scree::fuzz::fuzz_frame},
#if defined(SCREE_FUZZ_HAVE_CASE_XML)
    {"case_xml", scree::fuzz::fuzz_case_xml},
    {"materials_xml", scree::fuzz::fuzz_materials_xml},
#endif
#if defined(SCREE_FUZZ_HAVE_GRAIN_SIZE_CSV)
    {"grain_size_csv", scree::fuzz::fuzz_grain_size_csv},
#endif
#if defined(SCREE_FUZZ_HAVE_MESH)
    {"mesh_import", scree::fuzz::fuzz_mesh_import},
    {"mesh", scree::fuzz::fuzz_mesh},
#endif
  };
  for (const Target& target : targets) {
    INFO("target " << target.name);
    // Every target has seeds: an empty corpus would replay nothing and prove nothing.
    CHECK(replay(target.name, target.function) >= 3);
  }
}
