#include "membrane_forces.hpp"

#include "global_area.hpp"

#include <stdexcept>

namespace ghostflow::sim {

MembraneForces::MembraneForces(const std::vector<TriMesh>& meshes, const std::vector<CapsuleSpec>& capsules,
                               int threads) {
  if (meshes.size() != capsules.size() || meshes.empty())
    throw std::invalid_argument("MembraneForces: one mesh per capsule, at least one");
  for (std::size_t c = 0; c < meshes.size(); ++c) {
    const MembraneSpec& m = capsules[c].membrane;
    CapsuleTerms ct;
    // On node patches, Evans-Skalak's area term K/2 (J - 1)^2 leaves the elements, which keep
    // its shear part (the spec allows "node" for that law only).
    const bool nodal = m.area_discretisation == AreaDiscretisation::node;
    if (nodal && m.law != LawType::evans_skalak)
      throw std::invalid_argument("area_discretisation node: Evans-Skalak only");
    MembraneSpec element_law = m;
    if (nodal) element_law.beta = 0;
    auto elastic = std::make_unique<ElasticFem>(meshes[c], StrainEnergy::from_spec(element_law), threads, nodes_);
    ct.elastic = elastic.get();
    terms_.push_back(std::move(elastic));
    if (nodal) {
      auto area = std::make_unique<NodalAreaDilation>(meshes[c], area_modulus_in_law_units(m) / m.G, nodes_, threads);
      ct.nodal_area = area.get();
      terms_.push_back(std::move(area));
    }
    if (m.bending.modulus > 0) {
      auto bending = std::make_unique<HelfrichBending>(meshes[c], bending_in_flow_units(m), threads, nodes_);
      ct.bending = bending.get();
      terms_.push_back(std::move(bending));
    }
    if (m.global_area_modulus > 0)
      terms_.push_back(std::make_unique<GlobalAreaPenalty>(meshes[c], m.global_area_modulus / m.G, nodes_));
    capsules_.push_back(ct);
    nodes_ += meshes[c].nodes.size();
  }
}

void MembraneForces::forces(const Positions& x, std::vector<Vec3>& force) {
  force.assign(nodes_, Vec3::Zero());
  for (auto& t : terms_) t->add_forces(x, force);
}

void MembraneForces::force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) {
  out.assign(nodes_, Vec3::Zero());
  for (auto& t : terms_) t->add_force_derivative(x, v, out);
}

double MembraneForces::energy(const Positions& x) const {
  double E = 0;
  for (const auto& t : terms_) E += t->energy(x);
  return E;
}

}  // namespace ghostflow::sim
