#include "strain_energy.hpp"

#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {

StrainEnergy StrainEnergy::from_spec(const MembraneSpec& m) {
  if (!(m.G > 0)) throw std::invalid_argument("membrane G must be positive");
  const double M = 1.0 / m.G;  // the law's modulus in units of eta*gamma_dot*a
  switch (m.law) {
    case LawType::neo_hookean: return StrainEnergy(LawType::neo_hookean, M);
    case LawType::evans_skalak: return StrainEnergy(LawType::evans_skalak, M, m.beta * M);
    case LawType::skalak: return StrainEnergy(LawType::skalak, M, m.C);
    case LawType::quadratic:
      return StrainEnergy(LawType::quadratic, m.alpha[0] * M, m.alpha[1] * M, m.alpha[2] * M);
  }
  throw std::invalid_argument("unknown strain-energy law");
}

StrainEnergy::StrainEnergy(LawType law, double p0, double p1, double p2)
    : law_(law), p0_(p0), p1_(p1), p2_(p2) {}

EnergyDensity StrainEnergy::evaluate(double I, double J) const {
  EnergyDensity e;
  switch (law_) {
    case LawType::neo_hookean: {
      const double Eh = p0_;
      e.W = Eh / 6.0 * (I + 1.0 / (J * J) - 3.0);
      e.W_I = Eh / 6.0;
      e.W_J = -Eh / 3.0 / (J * J * J);
      e.W_JJ = Eh / (J * J * J * J);
      break;
    }
    case LawType::evans_skalak: {
      const double mu = p0_, K = p1_;
      e.W = 0.5 * K * (J - 1.0) * (J - 1.0) + mu * (I / (2.0 * J) - 1.0);
      e.W_I = mu / (2.0 * J);
      e.W_J = K * (J - 1.0) - mu * I / (2.0 * J * J);
      e.W_IJ = -mu / (2.0 * J * J);
      e.W_JJ = K + mu * I / (J * J * J);
      break;
    }
    case LawType::skalak: {
      const double Gs = p0_, C = p1_;
      const double I1 = I - 2.0, I2 = J * J - 1.0;
      e.W = 0.25 * Gs * (I1 * I1 + 2.0 * I1 - 2.0 * I2 + C * I2 * I2);
      e.W_I = 0.5 * Gs * (I1 + 1.0);
      e.W_J = Gs * J * (C * I2 - 1.0);
      e.W_II = 0.5 * Gs;
      e.W_JJ = Gs * (3.0 * C * J * J - C - 1.0);
      break;
    }
    case LawType::quadratic: {
      const double a1 = p0_, a2 = p1_, a3 = p2_;
      const double A = std::log(J);
      e.W = a1 * A + 0.5 * (a1 + a2) * A * A + a3 * (0.5 * I - A - 1.0);
      e.W_I = 0.5 * a3;
      e.W_J = (a1 + (a1 + a2) * A - a3) / J;
      e.W_JJ = (a2 + a3 - (a1 + a2) * A) / (J * J);
      break;
    }
  }
  return e;
}

double StrainEnergy::shear_modulus() const {
  switch (law_) {
    case LawType::neo_hookean: return p0_ / 3.0;
    case LawType::evans_skalak: return p0_;
    case LawType::skalak: return p0_;
    case LawType::quadratic: return p2_;
  }
  return 0;
}

double StrainEnergy::area_modulus() const {
  switch (law_) {
    case LawType::neo_hookean: return p0_;
    case LawType::evans_skalak: return p1_;
    case LawType::skalak: return p0_ * (1.0 + 2.0 * p1_);
    case LawType::quadratic: return p1_ + p2_;
  }
  return 0;
}

}  // namespace ghostflow::sim
