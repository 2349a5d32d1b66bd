#pragma once
// The membrane's forces as a sum of terms (force_term.hpp), each adding into one force vector over
// the run's global node array: the elastic FEM always, Helfrich bending when the membrane has a
// bending modulus. What the time step, the stable-dt estimate and the diagnostics call.
#include "elastic_fem.hpp"
#include "force_term.hpp"
#include "helfrich_bending.hpp"
#include "mesh.hpp"
#include "scene.hpp"

#include <memory>
#include <vector>

namespace ghostflow::sim {

class MembraneForces {
 public:
  // The terms of one capsule (scene.membrane): the elastic law, and bending if its modulus is > 0.
  MembraneForces(const TriMesh& reference, const MembraneSpec& membrane, int threads);

  // force = the sum of every term's forces (resized to the node count and zeroed first).
  void forces(const Positions& x, std::vector<Vec3>& force);
  // out = the sum of every term's force derivative along v, -H(x) v.
  void force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out);
  double energy(const Positions& x) const;

  const ElasticFem& elastic() const { return *elastic_; }
  const HelfrichBending* bending() const { return bending_; }
  const std::vector<std::unique_ptr<ForceTerm>>& terms() const { return terms_; }
  std::size_t node_count() const { return nodes_; }

 private:
  std::vector<std::unique_ptr<ForceTerm>> terms_;
  const ElasticFem* elastic_ = nullptr;
  const HelfrichBending* bending_ = nullptr;
  std::size_t nodes_ = 0;
};

}  // namespace ghostflow::sim
