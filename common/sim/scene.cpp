#include "sim/scene.hpp"

namespace ghostflow::sim {

double shear_modulus_in_law_units(const MembraneSpec& m) {
  switch (m.law) {
    case LawType::neo_hookean: return 1.0 / 3.0;  // G_s = Eh/3
    case LawType::evans_skalak: return 1.0;       // G is based on mu itself
    case LawType::skalak: return 1.0;             // G is based on G_s itself
    case LawType::quadratic: return m.alpha[2];   // alpha3 is the shear modulus
  }
  return 1.0;
}

double area_modulus_in_law_units(const MembraneSpec& m) {
  switch (m.law) {
    case LawType::neo_hookean: return 1.0;  // K = Eh
    case LawType::evans_skalak: return m.beta;
    case LawType::skalak: return 1.0 + 2.0 * m.C;
    case LawType::quadratic: return m.alpha[1] + m.alpha[2];  // K = alpha2 + alpha3 (eq 27)
  }
  return 1.0;
}

}  // namespace ghostflow::sim
