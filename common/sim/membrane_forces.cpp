#include "membrane_forces.hpp"

namespace ghostflow::sim {

MembraneForces::MembraneForces(const TriMesh& reference, const MembraneSpec& membrane, int threads)
    : nodes_(reference.nodes.size()) {
  auto elastic = std::make_unique<ElasticFem>(reference, StrainEnergy::from_spec(membrane), threads);
  elastic_ = elastic.get();
  terms_.push_back(std::move(elastic));
  if (membrane.bending.modulus > 0) {
    auto bending = std::make_unique<HelfrichBending>(reference, bending_in_flow_units(membrane), threads);
    bending_ = bending.get();
    terms_.push_back(std::move(bending));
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
