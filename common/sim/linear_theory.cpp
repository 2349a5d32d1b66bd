#include "linear_theory.hpp"

#include <algorithm>
#include <cmath>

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
  // Forcing of eq 17: (1/2) 5/(2 lambda + 3) = 1/2 for lambda = 1.
  auto rhs = [&](double k, double jk, double& dk, double& djk) {
    dk = A_ * k + B_ * jk + 0.5;
    djk = C_ * k + D_ * jk;
  };
  // The step resolves the fastest relaxation time (the stiffer eigenvalue of the matrix).
  const double tr = std::abs(A_ + D_);
  const double hmax = std::min(1e-3, 0.05 / std::max(tr, 1e-12));
  std::vector<double> out;
  out.reserve(times.size());
  double t = 0, k = 0, jk = 0;
  for (double target : times) {
    while (t < target - 1e-15) {
      const double h = std::min(hmax, target - t);
      double k1, j1, k2, j2, k3, j3, k4, j4;
      rhs(k, jk, k1, j1);
      rhs(k + 0.5 * h * k1, jk + 0.5 * h * j1, k2, j2);
      rhs(k + 0.5 * h * k2, jk + 0.5 * h * j2, k3, j3);
      rhs(k + h * k3, jk + h * j3, k4, j4);
      k += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      jk += h / 6.0 * (j1 + 2 * j2 + 2 * j3 + j4);
      t += h;
    }
    out.push_back(k + jk);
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
