#include "sim/membrane/strain_energy.hpp"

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

StrainEnergy::StrainEnergy(LawType law, double p0, double p1, double p2) : law_(law), p_{p0, p1, p2} {}

EnergyDensity StrainEnergy::evaluate(double I, double J) const {
  EnergyDensity e;
  FirstDerivatives d{};
  switch (law_) {
    case LawType::neo_hookean: d = first_derivatives<LawType::neo_hookean>(p_, I, J); break;
    case LawType::evans_skalak: d = first_derivatives<LawType::evans_skalak>(p_, I, J); break;
    case LawType::skalak: d = first_derivatives<LawType::skalak>(p_, I, J); break;
    case LawType::quadratic: d = first_derivatives<LawType::quadratic>(p_, I, J); break;
  }
  e.W_I = d.W_I;
  e.W_J = d.W_J;
  switch (law_) {
    case LawType::neo_hookean: {
      const double Eh = p_[0];
      e.W = Eh / 6.0 * (I + 1.0 / (J * J) - 3.0);
      e.W_JJ = Eh / (J * J * J * J);
      break;
    }
    case LawType::evans_skalak: {
      const double mu = p_[0], K = p_[1];
      e.W = 0.5 * K * (J - 1.0) * (J - 1.0) + mu * (I / (2.0 * J) - 1.0);
      e.W_IJ = -mu / (2.0 * J * J);
      e.W_JJ = K + mu * I / (J * J * J);
      break;
    }
    case LawType::skalak: {
      const double Gs = p_[0], C = p_[1];
      const double I1 = I - 2.0, I2 = J * J - 1.0;
      e.W = 0.25 * Gs * (I1 * I1 + 2.0 * I1 - 2.0 * I2 + C * I2 * I2);
      e.W_II = 0.5 * Gs;
      e.W_JJ = Gs * (3.0 * C * J * J - C - 1.0);
      break;
    }
    case LawType::quadratic: {
      const double a1 = p_[0], a2 = p_[1], a3 = p_[2];
      const double A = std::log(J);
      e.W = a1 * A + 0.5 * (a1 + a2) * A * A + a3 * (0.5 * I - A - 1.0);
      e.W_JJ = (a2 + a3 - (a1 + a2) * A) / (J * J);
      break;
    }
  }
  return e;
}

double StrainEnergy::shear_modulus() const {
  switch (law_) {
    case LawType::neo_hookean: return p_[0] / 3.0;
    case LawType::evans_skalak: return p_[0];
    case LawType::skalak: return p_[0];
    case LawType::quadratic: return p_[2];
  }
  return 0;
}

double StrainEnergy::area_modulus() const {
  switch (law_) {
    case LawType::neo_hookean: return p_[0];
    case LawType::evans_skalak: return p_[1];
    case LawType::skalak: return p_[0] * (1.0 + 2.0 * p_[1]);
    case LawType::quadratic: return p_[1] + p_[2];
  }
  return 0;
}

}  // namespace ghostflow::sim
