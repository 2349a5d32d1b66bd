#pragma once
// Strain-energy laws W per unit reference area, written in the two invariants every law here uses:
// I = l1^2 + l2^2 (trace of the right Cauchy-Green tensor) and J = l1 l2 (area ratio). Moduli
// are dimensionless, in units of eta*gamma_dot*a (so a modulus is (law units)/G).
//  neo-Hookean (eq 22):       W = Eh/6 (I + 1/J^2 - 3)
//  Evans-Skalak (docs/method.md#physics-notes): W = K/2 (J - 1)^2 + mu (I/(2J) - 1)   [consistent with eqs 27-28]
//  Skalak 1973:               W = Gs/4 (I1^2 + 2 I1 - 2 I2 + C I2^2), I1 = I - 2, I2 = J^2 - 1
//  quadratic (eq 15):         W = a1 A + (a1 + a2) A^2/2 + a3 (I/2 - A - 1), A = ln J
#include "sim/scene.hpp"

#include <cmath>

namespace ghostflow::sim {

// dW/dI and dW/dJ of one law at (I, J), for parameters p = (p0, p1, p2) as StrainEnergy keeps
// them. Inline and branch-free per law, so that the elastic element loop, instantiated once per
// law, vectorises across elements; evaluate() uses the same expressions.
struct FirstDerivatives {
  double W_I, W_J;
};

template <LawType L>
inline FirstDerivatives first_derivatives(const double* p, double I, double J) {
  if constexpr (L == LawType::neo_hookean) {
    return {p[0] / 6.0, -p[0] / 3.0 / (J * J * J)};
  } else if constexpr (L == LawType::evans_skalak) {
    return {p[0] / (2.0 * J), p[1] * (J - 1.0) - p[0] * I / (2.0 * J * J)};
  } else if constexpr (L == LawType::skalak) {
    return {0.5 * p[0] * ((I - 2.0) + 1.0), p[0] * J * (p[1] * (J * J - 1.0) - 1.0)};
  } else {
    return {0.5 * p[2], (p[0] + (p[0] + p[1]) * std::log(J) - p[2]) / J};
  }
}

struct EnergyDensity {
  double W = 0;    // energy per reference area
  double W_I = 0;  // dW/dI
  double W_J = 0;  // dW/dJ
  // Second derivatives, for the Hessian-vector product of the elastic term (implicit steps, the
  // stable-dt estimate).
  double W_II = 0, W_IJ = 0, W_JJ = 0;
};

class StrainEnergy {
 public:
  // Builds the dimensionless law of a membrane spec (moduli = law units / G).
  static StrainEnergy from_spec(const MembraneSpec& m);
  StrainEnergy(LawType law, double p0, double p1 = 0, double p2 = 0);

  EnergyDensity evaluate(double I, double J) const;
  LawType law() const { return law_; }
  // (p0, p1, p2) as first_derivatives() takes them.
  const double* parameters() const { return p_; }
  // Small-strain surface shear and area-dilation moduli (dimensionless).
  double shear_modulus() const;
  double area_modulus() const;
  // Pre-stress coefficient alpha1 of eq 15 (non-zero only for a quadratic law that sets it).
  double alpha1() const { return law_ == LawType::quadratic ? p_[0] : 0.0; }

 private:
  LawType law_;
  double p_[3];  // NH: Eh | ES: mu, K | Skalak: Gs, C | quadratic: a1, a2, a3
};

}  // namespace ghostflow::sim
