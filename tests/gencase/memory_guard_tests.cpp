// The memory check of scree-gencase (gencase/memory_guard.hpp): the estimate per particle, the
// MemAvailable line of /proc/meminfo, and the refusal with the numbers and what to change.
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "gencase/memory_guard.hpp"

using namespace scree::gencase;

TEST_CASE("the generation estimate counts the frame and the generation buffers",
          "[gencase][memory]") {
  const MemoryEstimate estimate = estimate_generation_memory(1000, 10, 100000);
  CHECK(estimate.particles == 101010);
  CHECK(estimate.bytes == 101010 * 48 + 1000 * 8 + 100000 * 16);
  CHECK(kFrameBytesPerParticle == 4 + 4 + 3 * 8 + 3 * 4 + 4);  // id, kind, position, ...

  // 2^32 - 1 fluid points (the most one box may hold): about 256 GiB.
  const std::uint64_t most = std::numeric_limits<std::uint32_t>::max();
  CHECK(estimate_generation_memory(0, 0, most).bytes == most * 64);

  // Saturates instead of wrapping around.
  const std::uint64_t huge = std::numeric_limits<std::uint64_t>::max() / 4;
  CHECK(estimate_generation_memory(huge, huge, huge).bytes ==
        std::numeric_limits<std::uint64_t>::max());

  CHECK(estimate_preview_memory(1000).bytes == 1000 * kPreviewBytesPerParticle);
}

TEST_CASE("MemAvailable is read from a /proc/meminfo text", "[gencase][memory]") {
  const std::string meminfo =
      "MemTotal:       32858088 kB\nMemFree:         1337428 kB\n"
      "MemAvailable:   22867620 kB\nBuffers:          402664 kB\n";
  REQUIRE(parse_mem_available(meminfo).has_value());
  CHECK(*parse_mem_available(meminfo) == std::uint64_t{22867620} * 1024);
  CHECK_FALSE(parse_mem_available("MemTotal: 100 kB\n").has_value());    // an old kernel
  CHECK_FALSE(parse_mem_available("MemAvailable: lots\n").has_value());  // damaged
  CHECK_FALSE(read_available_memory("/nonexistent/meminfo").has_value());
#if defined(__linux__)
  CHECK(read_available_memory().has_value());
#endif
}

TEST_CASE("a case needing more memory than is available is refused with the numbers",
          "[gencase][memory]") {
  const SourceLocation location{"fine.xml", 4, "<geometry>"};
  const MemoryEstimate estimate = estimate_generation_memory(0, 0, 1000000);  // 64 MB
  CHECK_NOTHROW(require_memory(estimate, std::uint64_t{1} << 30, location, "generating", "x"));
  CHECK_NOTHROW(require_memory(estimate, std::nullopt, location, "generating", "x"));
  REQUIRE_THROWS_WITH(
      require_memory(estimate, std::uint64_t{16} << 20, location, "generating the particles",
                     coarsen_remedy(0.001, 3)),
      Catch::Contains("fine.xml:4: <geometry>: generating the particles") &&
          Catch::Contains("up to 1000000 particles") && Catch::Contains("61.0 MiB (64000000") &&
          Catch::Contains("only 16.0 MiB (16777216 bytes) is available") &&
          Catch::Contains("MemAvailable") && Catch::Contains("use a larger dp (now 0.001 m") &&
          Catch::Contains("divides the count by 8"));
  CHECK_THAT(coarsen_remedy(0.01, 2), Catch::Contains("divides the count by 4"));
}

TEST_CASE("byte counts are written in binary units", "[gencase][memory]") {
  CHECK(format_bytes(512) == "512 bytes");
  CHECK(format_bytes(1536) == "1.5 KiB");
  CHECK(format_bytes(std::uint64_t{3} << 30) == "3.0 GiB");
}
