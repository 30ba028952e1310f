// The cell walk finds exactly the pairs a brute-force N^2 search finds (periodic images included).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "solver/backend/solver_settings.hpp"
#include "solver/neighbors/cell_grid.hpp"
#include "solver/neighbors/counting_sort.hpp"
#include "test_particles.hpp"

namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

double minimum_image(double difference, double length, bool periodic) {
  if (!periodic) return difference;
  return difference - length * std::round(difference / length);
}

void compare_with_brute_force(int dimensions, bool periodic, int cell_divisions) {
  const double dp = 0.01, length = 0.13;
  scree::io::CaseParameters parameters =
      scree::testing::box_parameters(dimensions, length, dp, periodic);
  parameters.cell_divisions = cell_divisions;
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  const double support = 2.0 * parameters.smoothing_length;

  // Random positions (not on a lattice), many near the walls and corners; on non-periodic axes
  // one in ten up to a particle spacing outside the domain (a particle that has left it before
  // the check removes it), which cell_of clamps into the first or last cell.
  std::uint64_t random_state = 12345 + dimensions * 10 + cell_divisions;
  std::vector<scree::Vector3d> positions(700);
  const auto coordinate = [&](bool axis_periodic) {
    const bool outside = !axis_periodic && scree::testing::uniform_number(random_state) < 0.1;
    const double u = scree::testing::uniform_number(random_state);
    if (!outside) return length * u;
    return u < 0.5 ? -2.0 * u * dp : length + (2.0 * u - 1.0) * dp;
  };
  for (auto& p : positions) {
    p.x = coordinate(periodic);
    p.y = dimensions == 2 ? 0.0 : coordinate(periodic);
    p.z = coordinate(periodic);
  }
  const scree::CellGrid& grid = settings.grid;
  std::vector<std::uint32_t> cells(positions.size()), permutation, cell_begin;
  for (std::size_t i = 0; i < positions.size(); ++i)
    cells[i] = grid.linear_index(grid.cell_of(positions[i]));
  scree::counting_sort_by_cell(cells, grid.cell_count(), permutation, cell_begin);
  std::vector<scree::Vector3d> sorted(positions.size());
  for (std::size_t j = 0; j < positions.size(); ++j) sorted[j] = positions[permutation[j]];
  REQUIRE(std::is_sorted(cells.begin(), cells.end()) == false);  // the input really was unsorted

  // The pairs within the support through the cell walk; none is visited twice.
  const scree::CellNeighbourWalker walker{grid, cell_begin.data()};
  PairSet walked;
  for (std::uint32_t a = 0; a < sorted.size(); ++a) {
    walker.for_each_segment(
        sorted[a], [&](std::uint32_t begin, std::uint32_t end, const scree::Vector3d& shift) {
          for (std::uint32_t b = begin; b < end; ++b) {
            if (b == a || scree::squared_norm(sorted[a] - (sorted[b] + shift)) >= support * support)
              continue;
            const bool inserted = walked.insert({permutation[a], permutation[b]}).second;
            REQUIRE(inserted);
          }
        });
  }
  PairSet brute;
  for (std::uint32_t a = 0; a < positions.size(); ++a)
    for (std::uint32_t b = 0; b < positions.size(); ++b) {
      if (a == b) continue;
      const double dx = minimum_image(positions[a].x - positions[b].x, length, periodic);
      const double dy =
          minimum_image(positions[a].y - positions[b].y, length, periodic && dimensions == 3);
      const double dz = minimum_image(positions[a].z - positions[b].z, length, periodic);
      if (dx * dx + dy * dy + dz * dz < support * support) brute.insert({a, b});
    }
  INFO("dimensions " << dimensions << " periodic " << periodic << " divisions " << cell_divisions);
  REQUIRE(brute.size() > positions.size());  // the test has real neighbours
  REQUIRE(walked == brute);
}

}  // namespace

TEST_CASE("cell walk equals brute-force N^2 neighbour search", "[neighbours]") {
  for (int dimensions : {2, 3})
    for (bool periodic : {false, true})
      for (int divisions : {1, 2}) compare_with_brute_force(dimensions, periodic, divisions);
}

TEST_CASE("counting sort is stable and drops flagged particles", "[neighbours]") {
  const std::vector<std::uint32_t> cells = {2, 0, 3, 2, 0, 1};  // 3 == cell_count: drop
  std::vector<std::uint32_t> permutation, cell_begin;
  scree::counting_sort_by_cell(cells, 3, permutation, cell_begin);
  REQUIRE(cell_begin == std::vector<std::uint32_t>{0, 2, 3, 5});
  REQUIRE(std::vector<std::uint32_t>(permutation.begin(), permutation.begin() + 5) ==
          std::vector<std::uint32_t>{1, 4, 5, 0, 3});
}
