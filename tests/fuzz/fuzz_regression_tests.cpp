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
