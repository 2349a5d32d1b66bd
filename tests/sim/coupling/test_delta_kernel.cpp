#include "sim/coupling/delta_kernel.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace ghostflow::sim;

namespace {
// Offsets of the four nodes from the point, in cells: r_m = s - (i0 + m).
double moment(KernelType k, double s, int p) {
  const Weights1D w = kernel_weights(k, s);
  double m = 0;
  for (int i = 0; i < 4; ++i) m += std::pow(s - (w.i0 + i), p) * w.w[i];
  return m;
}
}  // namespace

TEST_CASE("both kernels are partitions of unity at every offset", "[kernel]") {
  for (KernelType k : {KernelType::cosine, KernelType::peskin4}) {
    double worst = 0;
    for (int i = 0; i <= 1000; ++i) {
      const double s = -3.7 + 0.0137 * i;
      worst = std::max(worst, std::abs(moment(k, s, 0) - 1.0));
    }
    INFO("max |sum w - 1| = " << worst);
    CHECK(worst < 1e-14);
  }
}

TEST_CASE("Peskin 4-point kernel has a zero first moment, the cosine kernel only at symmetric points",
          "[kernel]") {
  double worst_peskin = 0, worst_cos = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double s = 0.001 * i;
    worst_peskin = std::max(worst_peskin, std::abs(moment(KernelType::peskin4, s, 1)));
    worst_cos = std::max(worst_cos, std::abs(moment(KernelType::cosine, s, 1)));
  }
  std::cout << "first moment: peskin4 max " << worst_peskin << ", cosine max " << worst_cos
            << " cells (the cosine kernel's interpolation ripple)\n";
  CHECK(worst_peskin < 1e-14);
  CHECK(std::abs(moment(KernelType::cosine, 0.0, 1)) < 1e-14);
  CHECK(std::abs(moment(KernelType::cosine, 0.5, 1)) < 1e-14);
  // Not zero elsewhere: this is why an interpolated exact shear ripples (docs/method.md#physics-notes).
  CHECK(worst_cos > 1e-3);
  CHECK(worst_cos < 0.05);
}

TEST_CASE("sum of squares of both kernels is 3/8 at every offset", "[kernel]") {
  for (KernelType k : {KernelType::cosine, KernelType::peskin4}) {
    double worst = 0;
    for (int i = 0; i <= 500; ++i) {
      const Weights1D w = kernel_weights(k, 0.002 * i);
      double q = 0;
      for (double x : w.w) q += x * x;
      worst = std::max(worst, std::abs(q - 0.375));
    }
    INFO("max |sum w^2 - 3/8| = " << worst);
    CHECK(worst < 1e-14);
  }
}

TEST_CASE("kernel weights are continuous across a cell boundary", "[kernel]") {
  for (KernelType k : {KernelType::cosine, KernelType::peskin4}) {
    const Weights1D a = kernel_weights(k, 5.0 - 1e-12);
    const Weights1D b = kernel_weights(k, 5.0);
    // Shifting by one node: a's weights 1..3 are b's 0..2 and a's node i0 weight vanishes.
    CHECK(a.i0 + 1 == b.i0);
    CHECK(std::abs(a.w[0]) < 1e-10);
    for (int m = 0; m < 3; ++m) CHECK(std::abs(a.w[m + 1] - b.w[m]) < 1e-10);
    CHECK(std::abs(b.w[3]) < 1e-10);
  }
}

TEST_CASE("the cosine kernel matches eq 8 of the paper", "[kernel]") {
  const double h = 0.1;
  for (double z : {-0.19, -0.05, 0.0, 0.07, 0.15}) {
    const double paper = (1.0 + std::cos(M_PI * z / (2 * h))) / (4 * h);
    CHECK(cosine_phi(z / h) / h == Approx(paper).epsilon(1e-14));
  }
  CHECK(cosine_phi(2.0) == 0.0);
}

TEST_CASE("the quarter-turn sin and cos agree with libm to an ulp or two on [0, 1]", "[kernel]") {
  double worst = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double f = i / 200000.0;
    double s, c;
    ghostflow::sim::quarter_turn_sincos(f, s, c);
    worst = std::max({worst, std::abs(s - std::sin(M_PI * 0.5 * f)), std::abs(c - std::cos(M_PI * 0.5 * f))});
  }
  INFO("max |error| " << worst);
  CHECK(worst < 4e-16);
}
