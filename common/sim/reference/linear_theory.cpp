#include "sim/reference/linear_theory.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

namespace ghostflow::sim {

LinearTheory::LinearTheory(const StrainEnergy& law)
    : LinearTheory(law.alpha1(), law.area_modulus(), law.shear_modulus()) {}

LinearTheory::LinearTheory(double a1, double K, double mu) {
  const double a2 = K - mu, a3 = mu;
  const double lambda = 1.0;
  const double c = 2.0 * (3.0 * lambda + 2.0) / (19.0 * lambda + 16.0);
  const double pre = 1.0 / (2.0 * lambda + 3.0);
  A_ = pre * (-2.0 * a2 - 6.0 * a3 + c * (-4.0 * a1 + 4.0 * a2 + 8.0 * a3));
  B_ = pre * (4.0 * a2 + 4.0 * a3 + c * (-4.0 * a1 - 8.0 * a2 - 8.0 * a3));
  C_ = 2.0 / (19.0 * lambda + 16.0) * (-4.0 * a1 + 4.0 * a2 + 8.0 * a3);
  D_ = 2.0 / (19.0 * lambda + 16.0) * (-4.0 * a1 - 8.0 * a2 - 8.0 * a3);
}

std::vector<double> LinearTheory::taylor_D(const std::vector<double>& times) const {
  // x' = M x + f with x = (K, J-K), f = (1/2, 0) (eq 17's forcing, (1/2) 5/(2 lambda + 3) for
  // lambda = 1), x(0) = 0: exactly x(t) = integral_0^t exp(M s) ds f, the top right column of
  // exp([[M, f], [0, 0]] t). Closed form rather than time stepping: a stiff membrane's fastest
  // relaxation time (~35 G / (22 beta) for Evans-Skalak) would need millions of small steps.
  Eigen::Matrix3d aug;
  aug << A_, B_, 0.5, C_, D_, 0.0, 0.0, 0.0, 0.0;
  std::vector<double> out;
  out.reserve(times.size());
  for (const double t : times) {
    const Eigen::Matrix3d e = (aug * t).exp();
    out.push_back(e(0, 2) + e(1, 2));
  }
  return out;
}

double LinearTheory::steady_taylor_D() const {
  // 0 = M x + (1/2, 0)  =>  x = -M^-1 (1/2, 0)
  const double det = A_ * D_ - B_ * C_;
  const double k = -0.5 * D_ / det;
  const double jk = 0.5 * C_ / det;
  return k + jk;
}

}  // namespace ghostflow::sim
