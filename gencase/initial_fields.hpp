// Initial velocity and pressure fields of a fluid box, from the case XML:
//
//   <box role="fluid" min="0 0 0" max="1 0 1">
//     <velocity x="-cos(2*pi*x)*sin(2*pi*z)" z="sin(2*pi*x)*cos(2*pi*z)"/>
//     <pressure value="-0.25*rhop0*(cos(4*pi*x)+cos(4*pi*z))"/>
//   </box>
//
// Each component is an expression in x, y, z (metres) and the constants pi, e and rhop0,
// evaluated by muParser at every lattice point of the box (functions sin, cos, tan, exp, sqrt,
// abs, min, max, ..., operators + - * / ^ and the ternary ?:). A named field replaces the
// expression: <pressure field="rotating_square_patch" .../> (rotating_square_patch_pressure).
// The density follows from the pressure by inverting Tait, rho = rhop0 (1 + p/B)^(1/gamma), with
// the resolved B = c0^2 rhop0 / gamma.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "gencase/gencase_error.hpp"
#include "solver/io/case_parameters.hpp"
#include "solver/io/frame.hpp"

namespace scree::gencase {

struct CaseDescription;

// One expression in x, y, z. Compiled once; evaluate() is not thread-safe (muParser keeps its
// variables in the object).
class FieldExpression {
 public:
  // Throws std::invalid_argument with muParser's message (and the position in the text) when
  // the expression does not parse or uses an unknown name; `reference_density` is rhop0.
  FieldExpression(const std::string& text, double reference_density);
  ~FieldExpression();
  FieldExpression(FieldExpression&&) noexcept;
  FieldExpression& operator=(FieldExpression&&) noexcept;

  double evaluate(const std::array<double, 3>& position) const;
  const std::string& text() const;

 private:
  struct Compiled;
  std::unique_ptr<Compiled> compiled_;
};

// The pressure of an inviscid square patch of side L rotating rigidly at angular velocity
// omega, with p = 0 on its free surface (Colagrossi 2005, PhD thesis, Univ. Rome La Sapienza;
// Le Touzé, Colagrossi, Colicchio & Greco 2013, Int. J. Numer. Meth. Fluids 73, 660-691):
//   p(x*, z*) = sum over odd m, n of
//       -32 rho omega^2 sin(m pi x*/L) sin(n pi z*/L) / (m n pi^2 ((m pi/L)^2 + (n pi/L)^2))
// with x*, z* measured from the patch's lower-left corner (0 <= x*, z* <= L). It solves
// laplace(p) = 2 rho omega^2 (the rigid rotation's pressure Poisson equation). At the centre
// p = -0.147343 rho omega^2 L^2. The sums run over m, n < kRotatingPatchTerms (odd), leaving
// an error below 1e-6 rho omega^2 L^2 at the centre.
inline constexpr int kRotatingPatchTerms = 200;
double rotating_square_patch_pressure(double x_star, double z_star, double side, double omega,
                                      double density);

// <pressure field="rotating_square_patch" side omega centre_x centre_z/>: a 2D field in x-z.
struct RotatingSquarePatch {
  double side = 1.0;
  double omega = 1.0;
  double centre_x = 0.0;
  double centre_z = 0.0;
};

struct FluidInitialFields {
  // <velocity x y z/>: absent components are 0; 2D cases have no y component.
  SourceLocation velocity_location;
  std::array<std::optional<FieldExpression>, 3> velocity;
  // <pressure value/> or <pressure field/>; neither: p = 0 (density rhop0).
  SourceLocation pressure_location;
  std::optional<FieldExpression> pressure;
  std::optional<RotatingSquarePatch> patch;

  bool has_velocity() const { return velocity[0] || velocity[1] || velocity[2]; }
  bool has_pressure() const { return pressure.has_value() || patch.has_value(); }
};

// Sets velocity and density of every fluid particle of `frame` whose first covering fluid box
// (in file order, the rule that also gives the hydrostatic density) has <velocity> or
// <pressure>. `resolved` gives B, gamma and rhop0. Throws GencaseError at the element when a
// value is not finite, the pressure is at or below -B (no density), the density falls outside
// [RhopOutMin, RhopOutMax], or a particle lies outside a rotating patch's square.
void apply_fluid_initial_fields(const CaseDescription& description,
                                const io::CaseParameters& resolved, io::Frame& frame);

// rho = rhop0 (1 + p/B)^(1/gamma): the Tait equation inverted; NaN when p <= -B.
double tait_density(const io::CaseParameters& parameters, double pressure);

}  // namespace scree::gencase
