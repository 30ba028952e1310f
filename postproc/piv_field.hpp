// A PIV-like velocity field on a plane, from the particles of one frame, as a PIV user would
// get it from a laser sheet: interrogation windows of side W on a grid of spacing S, a light
// sheet of thickness T around the plane.
//
// Window (i, j) is centred at origin + (W/2 + i S) e1 + (W/2 + j S) e2 (all inside the
// rectangle spanned by axis1 and axis2; e1, e2 their unit vectors, axis2 made orthogonal to
// axis1). Its velocity is the Shepard-normalised, kernel-weighted average of the fluid
// particles in the window and the sheet:
//   u_ij = sum_k V_k w_ij(x_k) u_k / sum_k V_k w_ij(x_k),   V_k = m_k / rho_k,
//   w_ij(x) = phi(xi; W) phi(eta; W) phi(zeta; T),
// (xi, eta, zeta) the particle's offsets from the window centre along e1, e2, n = e1 x e2 and
// phi(s; L) the top-hat of width L smoothed by the 1D Wendland C2 kernel of the case's h
// (the fraction of the kernel centred at s inside [-L/2, L/2]). The fluid fraction
// sum_k V_k w_ij / (W^2 T) is 1 in a window full of water: windows below `min_fill` are
// invalid (masked). In a 2D case (x-z plane) the sheet weight is 1 and the fraction uses W^2.
// Vorticity omega = dv/dx - du/dy by central differences between valid neighbour windows
// (one-sided where a neighbour is invalid, none where both are), as PIVlab and OpenPIV do.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "postproc/particle_view.hpp"
#include "solver/io/case_parameters.hpp"

namespace scree::postproc {

struct PivPlane {
  std::array<double, 3> origin = {0, 0, 0};
  std::array<double, 3> axis1 = {1, 0, 0};  // direction and extent of the field's x
  std::array<double, 3> axis2 = {0, 0, 1};  // direction and extent of the field's y
  double window = 0.0;
  double spacing = 0.0;
  double thickness = 0.0;
  double min_fill = 0.5;
};

struct PivField {
  std::uint32_t columns = 0, rows = 0;  // windows along e1, e2; index = j * columns + i
  double window = 0.0, spacing = 0.0;
  std::array<double, 3> origin = {0, 0, 0};  // the plane's origin
  std::array<double, 3> e1{}, e2{}, normal{};
  double time = 0.0;
  std::vector<double> x, y;                     // window centres in the plane (m from origin)
  std::vector<double> u, v;                     // in-plane velocity (m/s), 0 where invalid
  std::vector<std::array<double, 3>> velocity;  // 3D velocity (m/s), 0 where invalid
  std::vector<double> fluid_fraction;
  std::vector<std::uint8_t> valid;  // 1: enough fluid
  std::vector<double> vorticity;    // 1/s, 0 where not computable
  std::vector<std::uint8_t> vorticity_valid;

  std::size_t index(std::uint32_t i, std::uint32_t j) const { return std::size_t(j) * columns + i; }
  // World position of the centre of window (i, j).
  std::array<double, 3> centre(std::uint32_t i, std::uint32_t j) const;
};

// Throws std::invalid_argument naming the option for a degenerate plane (zero or parallel axes,
// W or S or T <= 0, a rectangle smaller than one window).
PivField extract_piv_field(const ParticleView& particles, const io::CaseParameters& parameters,
                           const PivPlane& plane, double time);

// Recomputes `vorticity` and `vorticity_valid` from u, v and valid.
void compute_vorticity(PivField& field);

// phi(s; L) of the header, for h > 0 (exposed for tests).
double smoothed_top_hat(double offset, double width, double smoothing_length);

}  // namespace scree::postproc
