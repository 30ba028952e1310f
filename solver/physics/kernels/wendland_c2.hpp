// Wendland C2 kernel (Wendland 1995, Adv. Comput. Math. 4:389), support 2h:
//   W(q) = alpha_D (1 - q/2)^4 (2q + 1),  q = r/h in [0, 2],
//   alpha_D = 7 / (4 pi h^2) in 2D, 21 / (16 pi h^3) in 3D (Dehnen & Aly 2012, table 1, rescaled).
//   dW/dr = -5 alpha_D q (1 - q/2)^3 / h.
#pragma once

#include "solver/physics/host_device.hpp"

namespace scree {

struct WendlandC2Kernel {
  float smoothing_length;
  float normalisation;    // alpha_D
  float gradient_factor;  // -5 alpha_D / h^2, so that (1/r) dW/dr = gradient_factor (1-q/2)^3
  float inverse_smoothing_length;

  static WendlandC2Kernel make(float h, int dimensions) {
    constexpr float pi = 3.14159265358979323846f;
    WendlandC2Kernel kernel;
    kernel.smoothing_length = h;
    kernel.inverse_smoothing_length = 1.0f / h;
    kernel.normalisation =
        dimensions == 2 ? 7.0f / (4.0f * pi * h * h) : 21.0f / (16.0f * pi * h * h * h);
    kernel.gradient_factor = -5.0f * kernel.normalisation / (h * h);
    return kernel;
  }

  SCREE_HOSTDEVICE float support_radius() const { return 2.0f * smoothing_length; }

  SCREE_HOSTDEVICE SCREE_FORCEINLINE float value(float distance) const {
    const float q = distance * inverse_smoothing_length;
    if (q >= 2.0f) return 0.0f;
    const float w = 1.0f - 0.5f * q;
    const float w2 = w * w;
    return normalisation * w2 * w2 * (2.0f * q + 1.0f);
  }

  // (1/r) dW/dr: the gradient is grad_a W_ab = r_ab * gradient_over_distance(|r_ab|).
  SCREE_HOSTDEVICE SCREE_FORCEINLINE float gradient_over_distance(float distance) const {
    const float q = distance * inverse_smoothing_length;
    if (q >= 2.0f) return 0.0f;
    const float w = 1.0f - 0.5f * q;
    return gradient_factor * w * w * w;
  }
};

}  // namespace scree
