// Cubic spline kernel (Monaghan & Lattanzio 1985, Astron. Astrophys. 149:135), support 2h:
//   W(q) = alpha_D (1 - 3/2 q^2 + 3/4 q^3)   for 0 <= q < 1
//          alpha_D (2 - q)^3 / 4              for 1 <= q < 2
//   alpha_D = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D.
#pragma once

#include "solver/physics/host_device.hpp"

namespace scree {

struct CubicSplineKernel {
  float smoothing_length;
  float normalisation;  // alpha_D
  float inverse_smoothing_length;

  static CubicSplineKernel make(float h, int dimensions) {
    constexpr float pi = 3.14159265358979323846f;
    CubicSplineKernel kernel;
    kernel.smoothing_length = h;
    kernel.inverse_smoothing_length = 1.0f / h;
    kernel.normalisation = dimensions == 2 ? 10.0f / (7.0f * pi * h * h) : 1.0f / (pi * h * h * h);
    return kernel;
  }

  SCREE_HOSTDEVICE float support_radius() const { return 2.0f * smoothing_length; }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE float value(float distance) const {
    const float q = distance * inverse_smoothing_length;
    if (q >= 2.0f) return 0.0f;
    if (q < 1.0f) return normalisation * (1.0f - 1.5f * q * q + 0.75f * q * q * q);
    const float w = 2.0f - q;
    return normalisation * 0.25f * w * w * w;
  }

  // (1/r) dW/dr = (dW/dq) / (h^2 q); finite at q -> 0 for the inner branch.
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float gradient_over_distance(float distance) const {
    const float q = distance * inverse_smoothing_length;
    if (q >= 2.0f) return 0.0f;
    const float inverse_h2 = inverse_smoothing_length * inverse_smoothing_length;
    if (q < 1.0f) return normalisation * (-3.0f + 2.25f * q) * inverse_h2;
    const float w = 2.0f - q;
    return -0.75f * normalisation * w * w * inverse_h2 / q;
  }
};

}  // namespace scree
