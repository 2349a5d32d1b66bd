#pragma once
// Small-deformation theory of an initially spherical capsule in simple shear (Barthes-Biesel &
// Rallison 1981; the paper's eqs 17-21 with lambda = 1, equal viscosities). In units where
// eta*gamma_dot*a = 1 the coefficients are alpha1 (pre-stress), alpha2 = K - mu, alpha3 = mu;
// D(t) = K(t) + (J-K)(t) with K(0) = (J-K)(0) = 0 (docs/method.md#physics-notes). Inclination: 45 degrees.
#include "sim/membrane/strain_energy.hpp"

#include <vector>

namespace ghostflow::sim {

class LinearTheory {
 public:
  explicit LinearTheory(const StrainEnergy& law);
  LinearTheory(double alpha1, double area_modulus, double shear_modulus);

  // Taylor parameter at each time (gamma_dot t) from rest at t = 0: the linear system's exact
  // solution (a matrix exponential), however stiff the membrane.
  std::vector<double> taylor_D(const std::vector<double>& times) const;
  double steady_taylor_D() const;

 private:
  double A_, B_, C_, D_;  // eq 17 matrix
};

}  // namespace ghostflow::sim
