// Procedural rocks: closed, irregular, outward-oriented triangle meshes from a seed and a few
// shape parameters, for debris cases without scanned geometry.
//
// Method. An icosphere (primitive_meshes.hpp) of unit radius is displaced radially,
// r(u) = 1 + roughness * n(u), by a smooth noise n on the unit sphere: a sum of compactly
// supported bumps s_k (1 - |u - c_k|² / h_k²)³ (Wendland-like, C² smooth) at three scales, with
// seeded centres c_k, radii h_k and signs s_k, normalized so that max |n| over the vertices is 1.
// Since roughness < 1 keeps r > 0, every vertex stays on its own ray from the centre, and the
// central projection of each triangle onto the sphere is the icosphere's spherical triangle:
// the surface is star-shaped about the centre, hence closed, manifold, free of
// self-intersections and outward oriented (it cannot fold, whatever the noise).
// The rough sphere is then mapped linearly, x' = K Q (x - c): c its centre of mass, Q the
// rotation onto its principal axes (largest second moment along x), K the scaling that gives
// the requested axes. A linear map of positive determinant keeps all four properties and
// transforms the second-moment tensor exactly (Σ' = K Q Σ Qᵀ K), so the equivalent ellipsoid
// (same volume second moments: Σ_ii / V = a_i² / 5) has exactly the semi-axes
// a = size / 2, b = elongation a, c = flatness b along x, y, z, centred at the origin.
//
// Determinism. Random numbers are SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable
// pseudorandom number generators") raw 64-bit integers mapped to doubles here (the top 53
// bits times 2^-53), never a standard-library distribution (their algorithms differ between
// implementations); the noise uses only +, -, *, / and sqrt (correctly rounded in IEEE 754), so
// the same seed gives the same vertices wherever the compiler makes the same floating-point
// contractions.
#pragma once

#include <cstdint>

#include "geometry/mesh.hpp"

namespace scree::geometry {

struct RockParameters {
  std::uint64_t seed = 1;
  double size = 1.0;        ///< longest axis 2a of the equivalent ellipsoid (mesh units)
  double elongation = 0.7;  ///< b / a, in (0, 1]
  double flatness = 0.7;    ///< c / b, in (0, 1]
  double roughness = 0.15;  ///< largest radial displacement of the unit sphere, in [0, 0.5]
  int subdivisions = 4;     ///< icosphere subdivisions, 2..6 (20 * 4^n triangles)
};

/// Throws std::invalid_argument naming the parameter when one is out of range.
void validate_rock_parameters(const RockParameters& parameters);

/// The rock of `parameters` (see the method above): centred at the origin, principal axes
/// along x (longest), y, z (shortest).
Mesh make_procedural_rock(const RockParameters& parameters);

}  // namespace scree::geometry
