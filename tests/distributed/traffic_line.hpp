// The ranks' traffic line of a solver log ("... (N of M overlapped with computation)",
// MpiRankExchange::describe): N, for the tests of CPU and GPU ranks.
#pragma once

#include <catch2/catch.hpp>
#include <string>

namespace scree::testing {

inline int overlapped_exchanges(const std::string& log) {
  const auto end = log.rfind(" overlapped with computation)");
  REQUIRE(end != std::string::npos);
  const auto of = log.rfind(" of ", end);
  const auto begin = log.rfind('(', of) + 1;
  return std::stoi(log.substr(begin, of - begin));
}

}  // namespace scree::testing
