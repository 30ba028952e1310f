// The cell grid of the neighbour search. Particles are sorted by cell every step (no stored
// neighbour lists, as in DualSPHysics: Dominguez et al. 2011, Comput. Phys. Commun. 182:1386).
// Cells are numbered x fastest, so the cells of one row of a particle's neighbourhood are one
// contiguous run of particles: the walk visits (2k+1)^2 runs in 3D, 2k+1 in 2D, where the cell
// size is (kernel support)/k.
//
// Both backends walk the whole box of cells. Clipping it to a sphere around the particle (92 of
// the 125 cells of h for a support of 2h) measured no faster on either: on the GPU the threads of
// a warp then walk different rows and diverge, on the CPU the pre-filter reads whole runs
// (docs/benchmarks.md).
#pragma once

#include <cmath>
#include <cstdint>

#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

struct CellCoordinates {
  int x, y, z;
};

struct CellGrid {
  Vector3d origin;     // domain minimum
  Vector3d cell_size;  // per axis; periodic axes: period / count exactly
  Vector3d inverse_cell_size;
  int counts[3];        // cells per axis
  int search_range[3];  // cells searched on each side, per axis (0 on a 2D case's y)
  bool periodic[3];
  Vector3d period;  // domain extent on each axis

  SCREE_HOSTDEVICE std::uint32_t cell_count() const {
    return static_cast<std::uint32_t>(counts[0]) * static_cast<std::uint32_t>(counts[1]) *
           static_cast<std::uint32_t>(counts[2]);
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE static int clamp_index(int value, int count) {
    return value < 0 ? 0 : (value >= count ? count - 1 : value);
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE CellCoordinates cell_of(const Vector3d& position) const {
    return {clamp_index(static_cast<int>(floor((position.x - origin.x) * inverse_cell_size.x)),
                        counts[0]),
            clamp_index(static_cast<int>(floor((position.y - origin.y) * inverse_cell_size.y)),
                        counts[1]),
            clamp_index(static_cast<int>(floor((position.z - origin.z) * inverse_cell_size.z)),
                        counts[2])};
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE std::uint32_t linear_index(int x, int y, int z) const {
    return static_cast<std::uint32_t>(x) +
           static_cast<std::uint32_t>(counts[0]) *
               (static_cast<std::uint32_t>(y) +
                static_cast<std::uint32_t>(counts[1]) * static_cast<std::uint32_t>(z));
  }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE std::uint32_t linear_index(const CellCoordinates& c) const {
    return linear_index(c.x, c.y, c.z);
  }

  // Wraps a cell index on a periodic axis; returns false if a non-periodic index is outside.
  // `shift` receives the offset to add to a neighbour's position (its periodic image).
  SCREE_HOSTDEVICE SCREE_FORCEINLINE bool wrap(int axis, int& index, double& shift) const {
    shift = 0.0;
    if (index >= 0 && index < counts[axis]) return true;
    if (!periodic[axis]) return false;
    const double length = component(period, axis);
    if (index < 0) {
      index += counts[axis];
      shift = -length;
    } else {
      index -= counts[axis];
      shift = length;
    }
    return true;
  }
};

// The periodic image of a run of the walk (its `shift`) in one byte: each axis's shift (-1, 0,
// +1 periods) in base 3. Kept with candidates that are visited again later (DEM contact
// candidates).
SCREE_HOSTDEVICE SCREE_FORCEINLINE std::uint8_t encode_image(const Vector3d& shift) {
  const int x = shift.x > 0.0 ? 2 : (shift.x < 0.0 ? 0 : 1);
  const int y = shift.y > 0.0 ? 2 : (shift.y < 0.0 ? 0 : 1);
  const int z = shift.z > 0.0 ? 2 : (shift.z < 0.0 ? 0 : 1);
  return static_cast<std::uint8_t>(x + 3 * y + 9 * z);
}

SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d decode_image(std::uint8_t image,
                                                         const Vector3d& period) {
  const int x = image % 3 - 1, y = (image / 3) % 3 - 1, z = image / 9 - 1;
  return {x == 0 ? 0.0 : x * period.x, y == 0 ? 0.0 : y * period.y, z == 0 ? 0.0 : z * period.z};
}

// Whether any cell around `position` (the cells the walk below visits) has its flag set; used to
// skip wall particles with no fluid within reach, whose rates are exactly zero.
SCREE_HOSTDEVICE SCREE_FORCEINLINE bool any_flagged_cell_around(const CellGrid& grid,
                                                                const Vector3d& position,
                                                                const std::uint8_t* cell_flags) {
  const CellCoordinates centre = grid.cell_of(position);
  for (int dz = -grid.search_range[2]; dz <= grid.search_range[2]; ++dz) {
    int cell_z = centre.z + dz;
    double shift;
    if (!grid.wrap(2, cell_z, shift)) continue;
    for (int dy = -grid.search_range[1]; dy <= grid.search_range[1]; ++dy) {
      int cell_y = centre.y + dy;
      if (!grid.wrap(1, cell_y, shift)) continue;
      for (int dx = -grid.search_range[0]; dx <= grid.search_range[0]; ++dx) {
        int cell_x = centre.x + dx;
        if (!grid.wrap(0, cell_x, shift)) continue;
        if (cell_flags[grid.linear_index(cell_x, cell_y, cell_z)]) return true;
      }
    }
  }
  return false;
}

// Walks the contiguous particle runs of the cells around a particle. `cell_begin` has
// cell_count()+1 entries: the particles of cell c are [cell_begin[c], cell_begin[c+1]).
// The callback receives (begin, end, shift) where shift is added to the neighbour position.
// Runs are visited z, then y, ascending; each run is one row's cells in ascending x.
struct CellNeighbourWalker {
  CellGrid grid;
  const std::uint32_t* cell_begin;

  template <class Visit>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void for_each_segment(const Vector3d& position,
                                                           Visit&& visit) const {
    for_each_run(position, [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift,
                               const CellCoordinates&) { visit(begin, end, shift); });
  }

  // The same walk, also telling each run's first cell: visit(begin, end, shift, first_cell),
  // where the run holds the cells first_cell.x, first_cell.x + 1, ... of row (first_cell.y,
  // first_cell.z) (for positions stored relative to their cell: openmp/candidate_filter.hpp).
  template <class Visit>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void for_each_run(const Vector3d& position,
                                                       Visit&& visit) const {
    const CellCoordinates centre = grid.cell_of(position);
    const int low[3] = {-grid.search_range[0], -grid.search_range[1], -grid.search_range[2]};
    const int high[3] = {grid.search_range[0], grid.search_range[1], grid.search_range[2]};
    walk(centre, low, high, visit);
  }

  // The same walk restricted to the cells that meet the box of half-width `radius` around
  // `position` (radius <= the support): for searches shorter than the kernel's, such as the
  // DEM's contacts within about 2.5 dp. Visits a subset of for_each_segment's runs, in the same
  // order.
  template <class Visit>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void for_each_segment_within(const Vector3d& position,
                                                                  double radius,
                                                                  Visit&& visit) const {
    const CellCoordinates centre = grid.cell_of(position);
    const double coordinate[3] = {position.x - grid.origin.x, position.y - grid.origin.y,
                                  position.z - grid.origin.z};
    const double inverse[3] = {grid.inverse_cell_size.x, grid.inverse_cell_size.y,
                               grid.inverse_cell_size.z};
    const int centre_index[3] = {centre.x, centre.y, centre.z};
    int low[3], high[3];
    for (int axis = 0; axis < 3; ++axis) {
      const int range = grid.search_range[axis];
      int from =
          static_cast<int>(floor((coordinate[axis] - radius) * inverse[axis])) - centre_index[axis];
      int to =
          static_cast<int>(floor((coordinate[axis] + radius) * inverse[axis])) - centre_index[axis];
      low[axis] = from < -range ? -range : (from > 0 ? 0 : from);
      high[axis] = to > range ? range : (to < 0 ? 0 : to);
    }
    walk(centre, low, high,
         [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift,
             const CellCoordinates&) { visit(begin, end, shift); });
  }

 private:
  // The runs of row (cell_y, cell_z) from x cell centre_x + low_x to centre_x + high_x: one run,
  // or with periodic x up to three (inside, wrapped below, wrapped above).
  template <class Visit>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void visit_row(int centre_x, int low_x, int high_x, int cell_y,
                                                    int cell_z, double shift_y, double shift_z,
                                                    Visit&& visit) const {
    if (!grid.periodic[0]) {
      const int first = centre_x + low_x < 0 ? 0 : centre_x + low_x;
      const int last = centre_x + high_x >= grid.counts[0] ? grid.counts[0] - 1 : centre_x + high_x;
      visit(cell_begin[grid.linear_index(first, cell_y, cell_z)],
            cell_begin[grid.linear_index(last, cell_y, cell_z) + 1],
            Vector3d{0.0, shift_y, shift_z}, CellCoordinates{first, cell_y, cell_z});
      return;
    }
    // Periodic x: up to three runs (wrapped below, inside, wrapped above).
    const int first = centre_x + low_x;
    const int last = centre_x + high_x;
    const int inside_first = first < 0 ? 0 : first;
    const int inside_last = last >= grid.counts[0] ? grid.counts[0] - 1 : last;
    visit(cell_begin[grid.linear_index(inside_first, cell_y, cell_z)],
          cell_begin[grid.linear_index(inside_last, cell_y, cell_z) + 1],
          Vector3d{0.0, shift_y, shift_z}, CellCoordinates{inside_first, cell_y, cell_z});
    if (first < 0) {
      visit(cell_begin[grid.linear_index(first + grid.counts[0], cell_y, cell_z)],
            cell_begin[grid.linear_index(grid.counts[0] - 1, cell_y, cell_z) + 1],
            Vector3d{-grid.period.x, shift_y, shift_z},
            CellCoordinates{first + grid.counts[0], cell_y, cell_z});
    }
    if (last >= grid.counts[0]) {
      visit(cell_begin[grid.linear_index(0, cell_y, cell_z)],
            cell_begin[grid.linear_index(last - grid.counts[0], cell_y, cell_z) + 1],
            Vector3d{grid.period.x, shift_y, shift_z}, CellCoordinates{0, cell_y, cell_z});
    }
  }

  template <class Visit>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void walk(const CellCoordinates& centre, const int low[3],
                                               const int high[3], Visit&& visit) const {
    for (int dz = low[2]; dz <= high[2]; ++dz) {
      int cell_z = centre.z + dz;
      double shift_z;
      if (!grid.wrap(2, cell_z, shift_z)) continue;
      for (int dy = low[1]; dy <= high[1]; ++dy) {
        int cell_y = centre.y + dy;
        double shift_y;
        if (!grid.wrap(1, cell_y, shift_y)) continue;
        visit_row(centre.x, low[0], high[0], cell_y, cell_z, shift_y, shift_z, visit);
      }
    }
  }
};

}  // namespace scree
