// The damping coefficient that gives a normal impact the restitution coefficient asked for.
// With F = k x^{3/2} + c sqrt(m k) x^{1/4} x' (hertz_contact.hpp, clamped at zero: never
// attractive), the impact in units of the contact's own length and time scales is
//   X'' = -max(0, X^{3/2} + c X^{1/4} X'),  X(0) = 0, X'(0) = 1,
// whose rebound speed -X'(T) at the return to X = 0 is the restitution e(c), the same at every
// impact speed (../shared/reference/dem/hertz_normal_impact.md). This integrates it (RK4, 4e4
// steps per contact time) and inverts e(c) by bisection.
#pragma once

namespace scree::bodies {

// The restitution of an impact with dimensionless damping c >= 0.
double restitution_for_damping(double damping_coefficient);

// The c in [0, 20] that gives restitution e, for 0 < e <= 1 (c = 0 for e = 1). Throws
// std::invalid_argument for e outside (0, 1] and for e below what c = 20 reaches (about 0.05).
double damping_for_restitution(double restitution);

}  // namespace scree::bodies
