// The slabs of the domain decomposition: balanced cuts on whole cell layers, owners that agree
// with the grid's cells, halo membership through a periodic boundary.
#include <catch2/catch.hpp>
#include <vector>

#include "solver/distributed/slab_decomposition.hpp"

using scree::CellGrid;
using scree::distributed::SlabDecomposition;

namespace {

CellGrid line_grid(int layers, bool periodic) {
  CellGrid grid{};
  grid.origin = {0.0, 0.0, 0.0};
  grid.cell_size = {0.1, 1.0, 1.0};
  grid.inverse_cell_size = {10.0, 1.0, 1.0};
  grid.counts[0] = layers;
  grid.counts[1] = 1;
  grid.counts[2] = 1;
  grid.periodic[0] = periodic;
  grid.period = {0.1 * layers, 1.0, 1.0};
  return grid;
}

}  // namespace

TEST_CASE("slabs hold equal counts and every slab keeps a layer", "[distributed]") {
  const CellGrid grid = line_grid(10, false);
  REQUIRE(SlabDecomposition::longest_axis(grid) == 0);
  SlabDecomposition slabs(grid, 0, 2);
  // Uniform counts: the cut in the middle.
  slabs.balance(std::vector<std::uint64_t>(10, 5));
  CHECK(slabs.first_layer(1) == 5);
  CHECK(slabs.owner_of(0.49) == 0);
  CHECK(slabs.owner_of(0.5) == 1);
  CHECK(slabs.owner_of(-3.0) == 0);  // clamped as the grid clamps
  CHECK(slabs.owner_of(7.0) == 1);
  // Everything in the first two layers: the first slab gets them, the rest of the layers go to the
  // second.
  slabs.balance({50, 50, 0, 0, 0, 0, 0, 0, 0, 0});
  CHECK(slabs.first_layer(1) == 1);
  // All in the last layer: the first slab keeps all the others but one layer is left.
  SlabDecomposition three(grid, 0, 3);
  three.balance({0, 0, 0, 0, 0, 0, 0, 0, 0, 90});
  CHECK(three.first_layer(1) == 8);
  CHECK(three.first_layer(2) == 9);
  CHECK(three.largest_part({0, 0, 0, 0, 0, 0, 0, 0, 0, 90}) == 90);
  CHECK(slabs.largest_part({50, 50, 0, 0, 0, 0, 0, 0, 0, 10}) == 60);  // layers 1 .. 9
  CHECK_THROWS_WITH(SlabDecomposition(line_grid(2, false), 0, 3).balance({1, 1}),
                    Catch::Contains("fewer than the 3 ranks"));
}

TEST_CASE("halo membership reaches through the periodic boundary", "[distributed]") {
  SlabDecomposition open(line_grid(10, false), 0, 2);
  open.balance(std::vector<std::uint64_t>(10, 1));  // slabs [0, 0.5) and [0.5, 1)
  CHECK(open.within(1, 0.45, 0.1));
  CHECK_FALSE(open.within(1, 0.35, 0.1));
  CHECK_FALSE(open.within(1, 0.02, 0.1));
  CHECK(open.near_boundary(0, 0.45, 0.1));
  CHECK_FALSE(open.near_boundary(0, 0.02, 0.1));  // the domain's end is no boundary
  SlabDecomposition periodic(line_grid(10, true), 0, 2);
  periodic.balance(std::vector<std::uint64_t>(10, 1));
  CHECK(periodic.within(1, 0.02, 0.1));  // 0.02 + 1.0 is 0.02 past slab 1's end
  CHECK(periodic.near_boundary(0, 0.02, 0.1));
  CHECK(periodic.within(0, 0.97, 0.1));
}
