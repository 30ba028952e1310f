// Moment-matched lattice bodies: the choice of surface particles that gives a body's particles
// the volume, centre of mass and inertia tensor of the continuous body it discretizes.
//
// Why. A body's particles are the lattice points inside its surface; their point-mass sums
// estimate the body's moments without bias (over lattice offsets E[Σ_k f(r_k)] dp^d = ∫ f dV),
// but for a given offset the count and the second moments fluctuate with how the surface falls
// between lattice points (the lattice-point discrepancy of the Gauss circle and sphere
// problems). For a disc or cylinder of 20 particles across this moves the polar moment by up
// to 2 %: measured over random offsets, up to 1.0 % in area and 2.0 % in the polar moment for a
// disc of D/dp = 20 (2D), 0.9 % in volume and 1.8 % in inertia for a cylinder of D = H = 20 dp.
//
// Method. The candidates are the lattice points within dp/2 of the surface, inside or outside
// (the points whose cell the surface cuts). Starting from the points inside, candidates are
// toggled (an outside one added, an inside one removed) one at a time, each time the toggle
// that most decreases
//   E = e0² + |e1|² + ‖e2‖²_F,
//   e0 = S0 − T0,   e1 = (S1 − T1) / L,   e2 = (S2 − T2) / L²,
// where, in units of dp about a reference point r0, S0 = N, S1 = Σ r_k, S2 = Σ r_k r_kᵀ are the
// point sums of the particles and T0 = V / dp^d, T1 = T0 (c − r0), T2 = C / dp^(d+2) + T0 (c − r0)
// (c − r0)ᵀ the same moments of the continuous body (volume V, centre c, central second moment
// C = ½ tr(I) 1 − I from its inertia I at unit density), and L² = tr(C) / V / dp² (the body's
// squared radius of gyration, in dp²) makes the three terms comparable, each in particles. A
// toggle of r with sign s (+1 adds, −1 removes) changes E by
//   ΔE = 2 s (e0 + e1·r / L + e2 : r rᵀ / L²) + 1 + |r|² / L² + |r|⁴ / L⁴;
// the search stops when no toggle decreases E. Each point toggled lies within dp/2 of the
// surface, so the body's surface stays within the lattice's resolution while its particle
// volume, centre and inertia (computed from the particles as always, lattice_mass_properties.hpp)
// match the continuous body's to about one particle's contribution.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/mass_properties.hpp"

namespace scree::geometry {

/// Point sums about a reference point, in units of dp: count, Σ r, Σ r rᵀ.
struct MomentSums {
  double count = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();

  void add(const Eigen::Vector3d& r, double sign = 1.0) {
    count += sign;
    first += sign * r;
    second.noalias() += sign * r * r.transpose();
  }
};

/// T0, T1, T2 above for a continuous body at unit density (`continuous.volume` is its volume,
/// or its area per unit depth in 2D), about `reference`, for lattice spacing `dp` in
/// `dimensions` (2 or 3).
MomentSums continuous_moment_sums(const MassProperties& continuous,
                                  const Eigen::Vector3d& reference, double dp, int dimensions);

/// For each candidate (position relative to the reference in units of dp, and whether it is in
/// the body now), whether to toggle it: the greedy search above starting from `current`.
std::vector<bool> moment_matching_toggles(const MomentSums& current, const MomentSums& target,
                                          const std::vector<Eigen::Vector3d>& candidates,
                                          const std::vector<bool>& candidate_in_body);

}  // namespace scree::geometry
