// Helpers of the 2D (x-z plane) fluid measures: the fluid particles of a frame, their kinetic
// energy, and each particle's nearest-neighbour distance (particle disorder).
#pragma once

#include <array>
#include <vector>

#include "solver/io/frame.hpp"

namespace scree::validation {

struct PlaneParticles {
  std::vector<std::array<double, 2>> position;  // (x, z), m
  std::vector<std::array<double, 2>> velocity;  // (u, w), m/s
  std::vector<double> density;                  // kg/m^3
};

// The fluid particles of a 2D frame.
PlaneParticles plane_fluid_particles(const io::Frame& frame);

// Sum over particles of |v|^2 (the kinetic energy divided by m/2: every fluid particle of a case
// has the same mass, so ratios of this are ratios of kinetic energy).
double sum_speed_squared(const PlaneParticles& particles);

// Distance from each particle to its nearest other particle, capped at `cap` (no neighbour
// within `cap`: `cap`). Axes with period[axis] > 0 wrap with that period (the particles lie in
// [origin, origin + period)); others are open. A cell grid of cells at least `cap` wide.
std::vector<double> nearest_neighbour_distances(const std::vector<std::array<double, 2>>& points,
                                                double cap, const std::array<double, 2>& origin,
                                                const std::array<double, 2>& period);

struct DisorderStatistics {
  double close_fraction = 0;  // fraction with nearest neighbour closer than 0.5 dp
  double spread = 0;          // standard deviation of nearest-neighbour distance / dp
  double minimum = 0;         // smallest nearest-neighbour distance / dp
};
DisorderStatistics disorder_statistics(const std::vector<double>& distances, double dp);

}  // namespace scree::validation
