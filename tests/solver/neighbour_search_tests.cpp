// The cell walk finds exactly the pairs a brute-force N^2 search finds (periodic images included).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <tuple>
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

  const scree::CellNeighbourWalker walker{grid, cell_begin.data()};
  // The pairs within the support from each particle's position in `at` (sorted order), through
  // the whole box (for_each_segment) or through the clipped rows (for_each_run_in_row); neither
  // visits a pair twice.
  const auto pairs_found = [&](const std::vector<scree::Vector3d>& at, bool by_rows) {
    PairSet pairs;
    for (std::uint32_t a = 0; a < at.size(); ++a) {
      const auto keep = [&](std::uint32_t begin, std::uint32_t end, const scree::Vector3d& shift) {
        for (std::uint32_t b = begin; b < end; ++b) {
          if (b == a || scree::squared_norm(at[a] - (at[b] + shift)) >= support * support) continue;
          const bool inserted = pairs.insert({permutation[a], permutation[b]}).second;
          REQUIRE(inserted);
        }
      };
      if (!by_rows) {
        walker.for_each_segment(at[a], keep);
        continue;
      }
      const scree::CellCoordinates centre = grid.cell_of(at[a]);
      for (int row = 0; row < walker.row_count(); ++row)
        walker.for_each_run_in_row(
            at[a], centre, row,
            [&](std::uint32_t begin, std::uint32_t end, const scree::Vector3d& shift,
                const scree::CellCoordinates&) { keep(begin, end, shift); });
    }
    return pairs;
  };
  const PairSet walked = pairs_found(sorted, false);
  // The walk row by row (the CUDA backend's compacted pass), clipped to a sphere, visits part of
  // each of the same runs, in the same order, with the same shifts, and finds the same pairs.
  using Run = std::tuple<std::uint32_t, std::uint32_t, double, double, double, int, int, int>;
  const auto recorder = [](std::vector<Run>& runs) {
    return [&runs](std::uint32_t begin, std::uint32_t end, const scree::Vector3d& shift,
                   const scree::CellCoordinates& first) {
      runs.emplace_back(begin, end, shift.x, shift.y, shift.z, first.x, first.y, first.z);
    };
  };
  std::size_t rows_with_runs = 0, clipped_candidates = 0, box_candidates = 0;
  for (std::uint32_t a = 0; a < sorted.size(); ++a) {
    std::vector<Run> whole, by_row;
    walker.for_each_run(sorted[a], recorder(whole));
    const scree::CellCoordinates centre = grid.cell_of(sorted[a]);
    for (int row = 0; row < walker.row_count(); ++row) {
      const std::size_t before = by_row.size();
      walker.for_each_run_in_row(sorted[a], centre, row, recorder(by_row));
      rows_with_runs += by_row.size() > before;
    }
    std::size_t next = 0;  // each clipped run lies inside a later-or-same whole run
    for (const Run& run : by_row) {
      while (next < whole.size() && !(std::get<2>(whole[next]) == std::get<2>(run) &&
                                      std::get<3>(whole[next]) == std::get<3>(run) &&
                                      std::get<4>(whole[next]) == std::get<4>(run) &&
                                      std::get<6>(whole[next]) == std::get<6>(run) &&
                                      std::get<7>(whole[next]) == std::get<7>(run) &&
                                      std::get<0>(whole[next]) <= std::get<0>(run) &&
                                      std::get<1>(run) <= std::get<1>(whole[next])))
        ++next;
      REQUIRE(next < whole.size());
      clipped_candidates += std::get<1>(run) - std::get<0>(run);
    }
    for (const Run& run : whole) box_candidates += std::get<1>(run) - std::get<0>(run);
  }
  REQUIRE(pairs_found(sorted, true) == walked);
  REQUIRE(clipped_candidates < box_candidates);
  // After the sort the particles move (the half-step pass walks the sort's cells from the
  // predicted positions): by up to 0.05 h per axis, within the sphere's margin, the clipped rows
  // still find every pair the box finds.
  std::vector<scree::Vector3d> moved = sorted;
  const double motion = 0.05 * parameters.smoothing_length;
  for (auto& p : moved) {
    p.x += motion * (2.0 * scree::testing::uniform_number(random_state) - 1.0);
    if (dimensions == 3) p.y += motion * (2.0 * scree::testing::uniform_number(random_state) - 1.0);
    p.z += motion * (2.0 * scree::testing::uniform_number(random_state) - 1.0);
  }
  const PairSet moved_pairs = pairs_found(moved, false);
  REQUIRE(moved_pairs.size() > positions.size());
  REQUIRE(pairs_found(moved, true) == moved_pairs);
  REQUIRE(rows_with_runs > sorted.size());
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

// Clipped to the sphere of 1.05 times its reach, the row walk visits about 92 of the box's 125
// cells of h (cell_grid.hpp): under three quarters of the candidates of a uniform fluid, every
// pair still found (the test above).
TEST_CASE("the row walk clipped to a sphere visits three quarters of the box's candidates",
          "[neighbours]") {
  const double dp = 0.01, length = 0.2;
  scree::io::CaseParameters parameters = scree::testing::box_parameters(3, length, dp, false);
  parameters.cell_divisions = 2;
  const scree::SolverSettings settings = scree::make_solver_settings(parameters);
  const scree::CellGrid& grid = settings.grid;
  std::uint64_t random_state = 2024;
  std::vector<scree::Vector3d> positions(20000);
  for (auto& p : positions)
    p = {length * scree::testing::uniform_number(random_state),
         length * scree::testing::uniform_number(random_state),
         length * scree::testing::uniform_number(random_state)};
  std::vector<std::uint32_t> cells(positions.size()), permutation, cell_begin;
  for (std::size_t i = 0; i < positions.size(); ++i)
    cells[i] = grid.linear_index(grid.cell_of(positions[i]));
  scree::counting_sort_by_cell(cells, grid.cell_count(), permutation, cell_begin);
  const scree::CellNeighbourWalker walker{grid, cell_begin.data()};
  std::uint64_t clipped = 0, box = 0;
  for (const scree::Vector3d& position : positions) {
    const scree::CellCoordinates centre = grid.cell_of(position);
    // Only particles whose whole box lies inside the domain, so that the box has 125 cells.
    bool inside = true;
    for (int axis = 0; axis < 3; ++axis) {
      const int index = axis == 0 ? centre.x : (axis == 1 ? centre.y : centre.z);
      inside = inside && index >= 2 && index < grid.counts[axis] - 2;
    }
    if (!inside) continue;
    for (int row = 0; row < walker.row_count(); ++row)
      walker.for_each_run_in_row(position, centre, row,
                                 [&](std::uint32_t begin, std::uint32_t end, const scree::Vector3d&,
                                     const scree::CellCoordinates&) { clipped += end - begin; });
    for (int dz = -2; dz <= 2; ++dz)
      for (int dy = -2; dy <= 2; ++dy) {
        const std::uint32_t first = grid.linear_index(centre.x - 2, centre.y + dy, centre.z + dz);
        box += cell_begin[first + 5] - cell_begin[first];
      }
  }
  const double share = static_cast<double>(clipped) / static_cast<double>(box);
  INFO("clipped " << clipped << " of " << box << " candidates");
  REQUIRE(box > 1000000);
  REQUIRE(share > 0.69);
  REQUIRE(share < 0.78);
}

TEST_CASE("counting sort is stable and drops flagged particles", "[neighbours]") {
  const std::vector<std::uint32_t> cells = {2, 0, 3, 2, 0, 1};  // 3 == cell_count: drop
  std::vector<std::uint32_t> permutation, cell_begin;
  scree::counting_sort_by_cell(cells, 3, permutation, cell_begin);
  REQUIRE(cell_begin == std::vector<std::uint32_t>{0, 2, 3, 5});
  REQUIRE(std::vector<std::uint32_t>(permutation.begin(), permutation.begin() + 5) ==
          std::vector<std::uint32_t>{1, 4, 5, 0, 3});
}
