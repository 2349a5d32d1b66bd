#include "sim/membrane/strain_energy.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace ghostflow::sim;

namespace {
std::vector<StrainEnergy> all_laws() {
  // Moduli in units of eta*gamma_dot*a: Eh = 1 | mu = 1, K = 10 | Gs = 1, C = 2 | NH preset alphas.
  return {StrainEnergy(LawType::neo_hookean, 1.0), StrainEnergy(LawType::evans_skalak, 1.0, 10.0),
          StrainEnergy(LawType::skalak, 1.0, 2.0),
          StrainEnergy(LawType::quadratic, 0.0, 2.0 / 3.0, 1.0 / 3.0)};
}
double W(const StrainEnergy& law, double l1, double l2) {
  return law.evaluate(l1 * l1 + l2 * l2, l1 * l2).W;
}
}  // namespace

TEST_CASE("every law has zero energy and zero stress in the rest state", "[law]") {
  for (const auto& law : all_laws()) {
    const EnergyDensity e = law.evaluate(2.0, 1.0);
    CHECK(std::abs(e.W) < 1e-15);
    // P = F (2 W_I + W_J) at F = identity: the rest state is stress free.
    CHECK(std::abs(2 * e.W_I + e.W_J) < 1e-15);
  }
}

TEST_CASE("dW/dI and dW/dJ equal finite differences of W", "[law]") {
  for (const auto& law : all_laws()) {
    for (auto [I, J] : {std::pair{2.3, 1.1}, std::pair{2.05, 0.93}, std::pair{3.0, 1.4}}) {
      const double e = 1e-6;
      const EnergyDensity d = law.evaluate(I, J);
      const double dI = (law.evaluate(I + e, J).W - law.evaluate(I - e, J).W) / (2 * e);
      const double dJ = (law.evaluate(I, J + e).W - law.evaluate(I, J - e).W) / (2 * e);
      CHECK(d.W_I == Approx(dI).epsilon(1e-7));
      CHECK(d.W_J == Approx(dJ).epsilon(1e-7));
    }
  }
}

TEST_CASE("small-strain area and shear moduli match the declared ones", "[law]") {
  for (const auto& law : all_laws()) {
    const double s = 1e-4;
    // Isotropic stretch: W = (K/2) (J - 1)^2 to leading order.
    const double l = 1 + s, J = l * l;
    const double K = W(law, l, l) / (0.5 * (J - 1) * (J - 1));
    // Pure shear l1 = e^s, l2 = e^-s: W = 2 mu s^2 to leading order.
    const double mu = W(law, std::exp(s), std::exp(-s)) / (2 * s * s);
    INFO("law " << int(law.law()) << ": K " << K << " mu " << mu);
    CHECK(K == Approx(law.area_modulus()).epsilon(1e-3));
    CHECK(mu == Approx(law.shear_modulus()).epsilon(1e-3));
  }
}

TEST_CASE("the quadratic law with neo-Hookean coefficients agrees with neo-Hookean to second order",
          "[law]") {
  const StrainEnergy nh(LawType::neo_hookean, 1.0), q(LawType::quadratic, 0.0, 2.0 / 3.0, 1.0 / 3.0);
  const double s = 1e-3;
  CHECK(W(q, 1 + s, 1 - 0.5 * s) == Approx(W(nh, 1 + s, 1 - 0.5 * s)).epsilon(1e-2));
  // ... but not at large strain, where the laws differ (the reason Figs 2 and 5 say "quadratic").
  CHECK(std::abs(W(q, 1.5, 0.9) - W(nh, 1.5, 0.9)) > 1e-3);
}

TEST_CASE("Evans-Skalak from a spec uses mu = 1/G and K = beta/G", "[law]") {
  MembraneSpec m;
  m.law = LawType::evans_skalak;
  m.G = 0.01;
  m.beta = 10;
  const StrainEnergy law = StrainEnergy::from_spec(m);
  CHECK(law.shear_modulus() == Approx(100.0));
  CHECK(law.area_modulus() == Approx(1000.0));
}
