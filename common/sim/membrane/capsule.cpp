#include "sim/membrane/capsule.hpp"

#include "sim/membrane/force_term_kinds.hpp"

namespace ghostflow::sim {

const ForceTerm* Capsule::term(std::string_view name) const {
  for (const ForceTerm* t : terms_)
    if (t->name() == name) return t;
  return nullptr;
}

double Capsule::energy(const Positions& x, std::string_view column) const {
  double E = 0;
  for (const ForceTerm* t : terms_)
    for (const auto& kind : force_term_kinds())
      if (t->name() == kind.name && column == kind.energy_column) E += t->energy(x);
  return E;
}

}  // namespace ghostflow::sim
