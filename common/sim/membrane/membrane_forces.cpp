#include "sim/membrane/membrane_forces.hpp"

#include "sim/membrane/elastic_fem.hpp"
#include "sim/membrane/force_term_kinds.hpp"

#include <stdexcept>

namespace ghostflow::sim {

MembraneForces::MembraneForces(const std::vector<TriMesh>& meshes, const std::vector<CapsuleSpec>& capsules,
                               int threads) {
  if (meshes.size() != capsules.size() || meshes.empty())
    throw std::invalid_argument("MembraneForces: one mesh per capsule, at least one");
  for (std::size_t c = 0; c < meshes.size(); ++c) {
    std::vector<const ForceTerm*> own;
    const ElasticFem* elastic = nullptr;
    for (const ForceTermKind* kind : kinds_of(capsules[c].membrane)) {
      terms_.push_back(kind->build(meshes[c], capsules[c].membrane, threads, nodes_));
      own.push_back(terms_.back().get());
      if (!elastic) elastic = dynamic_cast<const ElasticFem*>(own.back());
    }
    if (!elastic) throw std::invalid_argument("MembraneForces: a capsule without an elastic term");
    capsules_.emplace_back(*elastic, std::move(own));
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
