// The libFuzzer entry point of one target: SCREE_FUZZ_FUNCTION names a function of
// fuzz_targets.hpp (set per executable in tests/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scree::fuzz::SCREE_FUZZ_FUNCTION(data, size);
}
