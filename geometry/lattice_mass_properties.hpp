// Mass properties of a rigid body made of lattice particles, each a point mass
// m = density * dp³ (the particle volume of a cubic lattice of spacing dp). These are the
// properties the solver integrates (M dV/dt = Σ m_k dv_k/dt, I dΩ/dt = Σ m_k (r_k − R) ×
// dv_k/dt), so they are exact for the discretized body, not for the mesh it came from.
//
// Point masses, without each particle cell's own inertia m dp²/6 per axis (a cube of side dp
// about its centre): over lattice offsets, the point sums of the lattice points inside a body
// are unbiased estimates of its continuous moments (E[Σ_k f(r_k)] dp³ = ∫ f dV), and adding the
// cells' inertia biases the moments by +M dp²/6 (for a sphere at D/dp = 20, +0.42 %: measured
// over 32 offsets, a mean error of +0.05 to +0.22 % without it, +0.47 to +0.63 % with it). What
// remains is the offset-to-offset fluctuation of the inside points, which bodies remove by
// moment matching (moment_matching.hpp).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/mass_properties.hpp"

namespace scree::geometry {

/// M = N m, R = (1/N) Σ r_k, I = Σ m (|r_k − R|² 1 − (r_k − R)(r_k − R)ᵀ); volume = N dp³.
/// Two passes (centre first, then second moments about it) to avoid cancellation far from
/// the origin. Throws std::invalid_argument for an empty set or dp <= 0.
MassProperties lattice_mass_properties(const std::vector<Eigen::Vector3d>& positions,
                                       double particle_spacing, double density);

}  // namespace scree::geometry
