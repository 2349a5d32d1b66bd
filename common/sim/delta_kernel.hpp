#pragma once
// Regularised delta functions with a support of four grid cells: the paper's cosine kernel
// (eqs 7-8) and Peskin's standard 4-point kernel. Both are applied as tensor products of 1D
// weights; the same weights serve spreading and interpolation, which makes the two exact adjoints.
#include "scene.hpp"

#include <cmath>

namespace ghostflow::sim {

// 1D weights of the four grid nodes i0..i0+3 nearest to coordinate `s` measured in grid cells
// (s = x/h). The weights sum to 1 (partition of unity) for both kernels.
struct Weights1D {
  int i0 = 0;
  double w[4] = {0, 0, 0, 0};
};

inline double cosine_phi(double r) {  // r in cells; h*delta_h(r h)
  const double a = std::abs(r);
  return a < 2.0 ? 0.25 * (1.0 + std::cos(M_PI * r * 0.5)) : 0.0;
}

inline double peskin4_phi(double r) {
  const double a = std::abs(r);
  if (a < 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) * 0.125;
  if (a < 2.0) return (5.0 - 2.0 * a - std::sqrt(-7.0 + 12.0 * a - 4.0 * a * a)) * 0.125;
  return 0.0;
}

inline Weights1D kernel_weights(KernelType k, double s) {
  Weights1D out;
  const double fl = std::floor(s);
  out.i0 = static_cast<int>(fl) - 1;
  const double f = s - fl;  // in [0,1): distances to nodes i0..i0+3 are f+1, f, f-1, f-2
  if (k == KernelType::cosine) {
    // cos(pi(r)/2) for the four offsets differ by quarter turns: one cos/sin pair suffices.
    const double c = std::cos(M_PI * 0.5 * f), sn = std::sin(M_PI * 0.5 * f);
    out.w[0] = 0.25 * (1.0 - sn);  // r = f+1: cos(pi/2 (f+1)) = -sin
    out.w[1] = 0.25 * (1.0 + c);   // r = f
    out.w[2] = 0.25 * (1.0 + sn);  // r = f-1: cos(pi/2 (f-1)) = sin
    out.w[3] = 0.25 * (1.0 - c);   // r = f-2: cos(pi/2 (f-2)) = -cos
  } else {
    for (int m = 0; m < 4; ++m) out.w[m] = peskin4_phi(f + 1.0 - m);
  }
  return out;
}

}  // namespace ghostflow::sim
