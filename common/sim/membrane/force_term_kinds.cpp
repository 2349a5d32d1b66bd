#include "sim/membrane/force_term_kinds.hpp"

#include "sim/membrane/elastic_fem.hpp"
#include "sim/membrane/global_area.hpp"
#include "sim/membrane/helfrich_bending.hpp"
#include "sim/membrane/nodal_area.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace ghostflow::sim {

namespace {

constexpr double none = std::numeric_limits<double>::infinity();

bool on_nodes(const MembraneSpec& m) { return m.area_discretisation == AreaDiscretisation::node; }
// Moduli in units of eta gamma_dot a (a law modulus M is 1/G there).
double shear(const MembraneSpec& m) { return shear_modulus_in_law_units(m) / m.G; }
double area(const MembraneSpec& m) { return area_modulus_in_law_units(m) / m.G; }
double bending(const MembraneSpec& m) { return m.bending.modulus / m.G; }
double zero(const MembraneSpec&) { return 0; }
double no_time_scale(const MembraneSpec&) { return none; }

// The law on the elements; on node patches Evans-Skalak's area term K/2 (J - 1)^2 leaves them
// for a term of its own, and they keep its shear part (the spec allows "node" for that law only).
std::unique_ptr<ForceTerm> build_elastic(const TriMesh& mesh, const MembraneSpec& m, int threads, std::size_t first) {
  if (on_nodes(m) && m.law != LawType::evans_skalak) throw std::invalid_argument("area_discretisation node: Evans-Skalak only");
  MembraneSpec element_law = m;
  if (on_nodes(m)) element_law.beta = 0;
  return std::make_unique<ElasticFem>(mesh, StrainEnergy::from_spec(element_law), threads, first);
}
std::unique_ptr<ForceTerm> build_nodal_area(const TriMesh& mesh, const MembraneSpec& m, int threads, std::size_t first) {
  return std::make_unique<NodalAreaDilation>(mesh, area(m), first, threads);
}
std::unique_ptr<ForceTerm> build_bending(const TriMesh& mesh, const MembraneSpec& m, int threads, std::size_t first) {
  return std::make_unique<HelfrichBending>(mesh, bending_in_flow_units(m), threads, first);
}
std::unique_ptr<ForceTerm> build_global_area(const TriMesh& mesh, const MembraneSpec& m, int, std::size_t first) {
  return std::make_unique<GlobalAreaPenalty>(mesh, m.global_area_modulus / m.G, first);
}

std::vector<ForceTermKind>& kinds() {
  // A global area penalty is counted in the limit as a local area modulus of the same size: on the
  // cases measured its own limit is about 4 times looser, so the rule errs towards more steps.
  static std::vector<ForceTermKind> table = {
      {"elastic", [](const MembraneSpec&) { return true; }, build_elastic,
       [](const MembraneSpec& m) { return on_nodes(m) ? shear(m) : area(m) + shear(m); }, zero,
       [](const MembraneSpec& m) { return 1 / shear(m); }, "energy", true},
      {"nodal_area", on_nodes, build_nodal_area, area, zero, no_time_scale, "energy", false},
      {"bending", [](const MembraneSpec& m) { return m.bending.modulus > 0; }, build_bending, zero, bending,
       [](const MembraneSpec& m) { return 1 / bending(m); }, "bending_energy", false},
      {"global_area", [](const MembraneSpec& m) { return m.global_area_modulus > 0; }, build_global_area,
       [](const MembraneSpec& m) { return m.global_area_modulus / m.G; }, zero, no_time_scale, "energy", false},
  };
  return table;
}

}  // namespace

const std::vector<ForceTermKind>& force_term_kinds() { return kinds(); }

std::vector<const ForceTermKind*> kinds_of(const MembraneSpec& m) {
  std::vector<const ForceTermKind*> out;
  for (const auto& k : kinds())
    if (k.applies(m)) out.push_back(&k);
  return out;
}

void add_force_term_kind(const ForceTermKind& kind) {
  for (const auto& k : kinds())
    if (std::string(k.name) == kind.name) throw std::invalid_argument(std::string("a force term ") + kind.name + " is in the table already");
  kinds().push_back(kind);
}

}  // namespace ghostflow::sim
