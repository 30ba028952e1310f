// Sampling by mass (geometry/debris_sampling.hpp) reproduces a grain-size curve: for the two
// reference curves of ../shared/reference/grain_size and a Fuller curve, at least 200 rocks and
// a cumulative mass curve within 0.02 of the target at every sieve size. The target fractions
// are read from the CSV by this test's own parser and the achieved curve is summed here, so
// neither the curve code nor the report checks itself.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/debris_sampling.hpp"
#include "geometry/debris_shapes.hpp"
#include "geometry/procedural_rock.hpp"
#include "geometry/random_stream.hpp"

using namespace scree::geometry;

namespace {

struct Table {
  std::vector<double> sizes, fractions;  // m, [0, 1]
};

// size_mm,percent_finer rows after '#' comments and a header.
Table read_table(const std::string& path) {
  std::ifstream in(path);
  Table table;
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double size = 0, percent = 0;
    row >> size >> percent;
    table.sizes.push_back(size / 1000);
    table.fractions.push_back(percent / 100);
  }
  return table;
}

std::vector<DebrisShape> procedural_shapes(int count, DebrisSizeMeaning meaning) {
  std::vector<DebrisShape> shapes;
  for (int s = 0; s < count; ++s) {
    RockParameters parameters;
    parameters.seed = 100 + s;
    parameters.subdivisions = 3;
    shapes.push_back(make_debris_shape(make_procedural_rock(parameters), "rock", meaning));
  }
  return shapes;
}

struct Outcome {
  std::size_t rocks = 0;
  double deviation = 0;  // max over sieves of |achieved - target|
};

// Draws `total_volume` m^3 of rock from the table's curve (the smallest size's fraction is the
// part below the first sieve, left out as the gencase debris field does) and compares.
Outcome draw_and_compare(const Table& table, double total_volume, DebrisSizeMeaning meaning,
                         std::uint64_t seed) {
  std::vector<GrainSizePoint> points;
  for (std::size_t i = 0; i < table.sizes.size(); ++i)
    points.push_back({table.sizes[i], table.fractions[i]});
  const GrainSizeCurve curve = GrainSizeCurve(points).truncated_below(table.sizes.front());
  const std::vector<DebrisShape> shapes = procedural_shapes(6, meaning);
  DebrisSamplingRequest request;
  request.curve = curve;
  request.density = 2650;
  request.total_mass = total_volume * 2650;
  for (const DebrisShape& shape : shapes)
    request.volume_per_size_cubed.push_back(shape.volume_per_size_cubed);
  request.seed = seed;
  const std::vector<DrawnRock> rocks = sample_debris_by_mass(request);
  Outcome outcome;
  outcome.rocks = rocks.size();
  double total = 0;
  for (const DrawnRock& rock : rocks) {
    // Each rock's mass is its shape's volume at its size, at the density.
    CHECK(rock.mass ==
          Approx(2650 * shapes[rock.shape].volume_per_size_cubed * std::pow(rock.size, 3)));
    CHECK(rock.size >= table.sizes.front());
    CHECK(rock.size <= table.sizes.back());
    total += rock.mass;
  }
  const double kept = 1 - table.fractions.front();
  for (std::size_t s = 0; s < table.sizes.size(); ++s) {
    double finer = 0;
    for (const DrawnRock& rock : rocks)
      if (rock.size <= table.sizes[s]) finer += rock.mass;
    const double target = (table.fractions[s] - table.fractions.front()) / kept;
    outcome.deviation = std::max(outcome.deviation, std::abs(finer / total - target));
  }
  return outcome;
}

std::string reference(const char* name) {
  return std::string(SCREE_SHARED_DIR) + "/reference/grain_size/" + name;
}

}  // namespace

TEST_CASE("mass sampling reproduces the reference grain-size curves", "[debris][sampling]") {
  for (const char* name : {"authume_rockfall_blocks.csv", "mcb3_debris_flow_boulders.csv"}) {
    const std::string path = reference(name);
    if (!std::filesystem::exists(path)) {
      WARN("SKIPPED: " << path << " is absent (../shared beside the checkout)");
      continue;
    }
    const Table table = read_table(path);
    REQUIRE(table.sizes.size() >= 5);
    // Enough rock that the largest one weighs at most a few percent of the total: the
    // authume blocks reach 1.1 m, the MCB3 boulders 5 m.
    const double volume = table.sizes.back() > 2 ? 3000.0 : 40.0;
    for (const auto meaning : {DebrisSizeMeaning::sieve, DebrisSizeMeaning::sphere}) {
      for (const std::uint64_t seed : {1, 2, 3}) {
        const Outcome outcome = draw_and_compare(table, volume, meaning, seed);
        std::cout << name << (meaning == DebrisSizeMeaning::sieve ? " sieve" : " sphere")
                  << " seed " << seed << ": " << outcome.rocks << " rocks, largest deviation "
                  << outcome.deviation << "\n";
        CHECK(outcome.rocks >= 200);
        CHECK(outcome.deviation <= 0.02);
      }
    }
  }
}

TEST_CASE("mass sampling reproduces a Fuller curve", "[debris][sampling]") {
  Table table;
  for (int i = 0; i <= 8; ++i) {
    const double size = 0.02 * std::pow(2.0, i / 2.0);  // sieves sqrt(2) apart, 20 to 320 mm
    table.sizes.push_back(size);
    table.fractions.push_back(std::sqrt(size / (0.02 * 16)));
  }
  for (const std::uint64_t seed : {4, 5}) {
    const Outcome outcome = draw_and_compare(table, 0.3, DebrisSizeMeaning::sieve, seed);
    std::cout << "Fuller n = 0.5 seed " << seed << ": " << outcome.rocks
              << " rocks, largest deviation " << outcome.deviation << "\n";
    CHECK(outcome.rocks >= 200);
    CHECK(outcome.deviation <= 0.02);
  }
}

TEST_CASE("too little mass for the curve's rocks draws few and says so", "[debris][sampling]") {
  DebrisSamplingRequest request;
  request.curve = GrainSizeCurve({{0.1, 0.0}, {0.2, 1.0}});
  request.density = 2650;
  request.total_mass = 1e-6;  // far less than one rock
  request.volume_per_size_cubed = {0.5};
  CHECK(sample_debris_by_mass(request).empty());
  request.total_mass = 1e9;
  request.maximum_rocks = 1000;
  CHECK_THROWS_AS(sample_debris_by_mass(request), std::length_error);
}
