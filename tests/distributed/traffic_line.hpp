// The ranks' traffic line of a solver log (MpiRankExchange::describe), for the tests of CPU and
// GPU ranks: N of "... (N of M overlapped with computation)" and of "... changed rank (N body
// particles)".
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

inline int body_migrants(const std::string& log) {
  const auto end = log.rfind(" body particles)");
  REQUIRE(end != std::string::npos);
  const auto begin = log.rfind('(', end) + 1;
  return std::stoi(log.substr(begin, end - begin));
}

}  // namespace scree::testing
