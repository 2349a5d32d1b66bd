#pragma once
// The membranes' forces as a sum of terms (force_term.hpp), each adding into one force vector over
// the run's global node array (capsule 0's nodes, then capsule 1's, ...): for every capsule the
// terms its membrane has, built from their kinds' table (force_term_kinds.hpp). What the time
// step, the stable-dt estimate and the diagnostics call; each capsule is a Capsule (capsule.hpp).
#include "sim/membrane/capsule.hpp"
#include "sim/membrane/force_term.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/scene.hpp"

#include <memory>
#include <vector>

namespace ghostflow::sim {

class MembraneForces {
 public:
  // `meshes[c]` the reference mesh of capsules[c] in its own numbering (build_capsule_meshes).
  MembraneForces(const std::vector<TriMesh>& meshes, const std::vector<CapsuleSpec>& capsules, int threads);

  // force = the sum of every term's forces (resized to the node count and zeroed first).
  void forces(const Positions& x, std::vector<Vec3>& force);
  // out = the sum of every term's force derivative along v, -H(x) v.
  void force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out);
  double energy(const Positions& x) const;

  std::size_t capsule_count() const { return capsules_.size(); }
  const Capsule& capsule(std::size_t c) const { return capsules_.at(c); }
  const std::vector<Capsule>& capsules() const { return capsules_; }
  const std::vector<std::unique_ptr<ForceTerm>>& terms() const { return terms_; }
  std::size_t node_count() const { return nodes_; }

 private:
  std::vector<std::unique_ptr<ForceTerm>> terms_;
  std::vector<Capsule> capsules_;
  std::size_t nodes_ = 0;
};

}  // namespace ghostflow::sim
