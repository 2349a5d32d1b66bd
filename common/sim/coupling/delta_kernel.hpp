#pragma once
// Regularised delta functions with a support of four grid cells: the paper's cosine kernel
// (eqs 7-8) and Peskin's standard 4-point kernel. Both are applied as tensor products of 1D
// weights; the same weights serve spreading and interpolation, which makes the two exact adjoints.
#include "sim/scene.hpp"

#include <algorithm>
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

// sin and cos of the quarter turn (pi/2) f for f in [0, 1], to within an ulp or two of libm,
// without its argument reduction: reflected onto [0, pi/4] (sin(pi/2 - a) = cos a) and evaluated
// with the minimax polynomials of Cephes (S. L. Moshier, sin.c: sincof, coscof), accurate to
// ~1e-16 there. Three of these per node per step were the largest cost of locating the nodes
// (libm's sincos is ~110 instructions); these are ~25 and vectorise.
inline void quarter_turn_sincos(double f, double& sn, double& cs) {
  const bool upper = f > 0.5;
  // min(f, 1 - f) is the reflection without a branch (a branch here stops loops over nodes
  // from vectorising).
  const double a = std::min(f, 1.0 - f) * (M_PI * 0.5);  // in [0, pi/4]
  const double z = a * a;
  const double s_a = a + a * z *
                             ((((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z +
                                  2.75573136213857245213e-6) * z - 1.98412698295895385996e-4) * z +
                                8.33333333332211858878e-3) * z) - 1.66666666666666307295e-1);
  const double c_a = 1.0 - 0.5 * z +
                     z * z *
                         (((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z -
                             2.75573141792967388112e-7) * z + 2.48015872888517045348e-5) * z -
                           1.38888888888730564116e-3) * z + 4.16666666666665929218e-2);
  sn = upper ? c_a : s_a;
  cs = upper ? s_a : c_a;
}

inline Weights1D kernel_weights(KernelType k, double s) {
  Weights1D out;
  const double fl = std::floor(s);
  out.i0 = static_cast<int>(fl) - 1;
  const double f = s - fl;  // in [0,1): distances to nodes i0..i0+3 are f+1, f, f-1, f-2
  if (k == KernelType::cosine) {
    // cos(pi(r)/2) for the four offsets differ by quarter turns: one cos/sin pair suffices.
    double sn, c;
    quarter_turn_sincos(f, sn, c);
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
