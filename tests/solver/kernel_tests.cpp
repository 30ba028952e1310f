// Kernel normalisation (integral of W over its support is 1) and gradient (matches the
// derivative of W), for both kernels in 2D and 3D.
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/physics/kernels/cubic_spline.hpp"
#include "solver/physics/kernels/wendland_c2.hpp"

namespace {

// Midpoint-rule integral of W over the plane or space, on a grid much finer than h.
template <class Kernel>
double integrate_kernel(const Kernel& kernel, int dimensions) {
  const double h = kernel.smoothing_length;
  const int samples = dimensions == 2 ? 800 : 160;
  const double step = 4.0 * h / samples;
  double sum = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double x = -2.0 * h + (i + 0.5) * step;
    for (int k = 0; k < samples; ++k) {
      const double z = -2.0 * h + (k + 0.5) * step;
      if (dimensions == 2) {
        sum += kernel.value(static_cast<float>(std::sqrt(x * x + z * z))) * step * step;
        continue;
      }
      for (int j = 0; j < samples; ++j) {
        const double y = -2.0 * h + (j + 0.5) * step;
        sum +=
            kernel.value(static_cast<float>(std::sqrt(x * x + y * y + z * z))) * step * step * step;
      }
    }
  }
  return sum;
}

template <class Kernel>
void check_gradient(const Kernel& kernel) {
  const float h = kernel.smoothing_length;
  for (float q = 0.05f; q < 1.99f; q += 0.07f) {
    const float r = q * h;
    const float step = 1e-3f * h;
    const double derivative =
        (double(kernel.value(r + step)) - double(kernel.value(r - step))) / (2.0 * step);
    const double analytic = double(kernel.gradient_over_distance(r)) * r;
    INFO("q = " << q);
    REQUIRE(analytic == Approx(derivative).epsilon(2e-3).margin(1e-4 * kernel.normalisation / h));
  }
  REQUIRE(kernel.value(2.0f * h) == 0.0f);
  REQUIRE(kernel.gradient_over_distance(2.0f * h) == 0.0f);
  REQUIRE(kernel.gradient_over_distance(0.5f * h) < 0.0f);
}

}  // namespace

TEST_CASE("Wendland C2 kernel integrates to one", "[kernel]") {
  for (int dimensions : {2, 3}) {
    const auto kernel = scree::WendlandC2Kernel::make(0.02f, dimensions);
    INFO("dimensions " << dimensions);
    REQUIRE(integrate_kernel(kernel, dimensions) == Approx(1.0).epsilon(2e-3));
  }
}

TEST_CASE("cubic spline kernel integrates to one", "[kernel]") {
  for (int dimensions : {2, 3}) {
    const auto kernel = scree::CubicSplineKernel::make(0.5f, dimensions);
    INFO("dimensions " << dimensions);
    REQUIRE(integrate_kernel(kernel, dimensions) == Approx(1.0).epsilon(2e-3));
  }
}

TEST_CASE("kernel gradients match the derivative of the kernel", "[kernel]") {
  for (int dimensions : {2, 3}) {
    check_gradient(scree::WendlandC2Kernel::make(0.02f, dimensions));
    check_gradient(scree::CubicSplineKernel::make(0.02f, dimensions));
  }
}

TEST_CASE("lattice sums: partition of unity and zero gradient inside a lattice", "[kernel]") {
  // On a regular lattice with h = 2 dp, sum_b V_b W_ab ~ 1 and sum_b V_b grad W_ab = 0.
  const float dp = 0.01f;
  const auto kernel = scree::WendlandC2Kernel::make(2.0f * dp, 3);
  double sum = 0.0, gradient_x = 0.0;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      for (int k = -5; k <= 5; ++k) {
        const float x = (i + 0.3f) * dp, y = j * dp, z = k * dp;  // offset: not symmetric
        const float r = std::sqrt(x * x + y * y + z * z);
        sum += kernel.value(r) * dp * dp * dp;
        gradient_x += kernel.gradient_over_distance(r) * x * dp * dp * dp;
      }
  REQUIRE(sum == Approx(1.0).epsilon(0.01));
  REQUIRE(std::abs(gradient_x) * dp < 0.01);
}
