#pragma once
// The membranes' forces as a sum of terms (force_term.hpp), each adding into one force vector over
// the run's global node array (capsule 0's nodes, then capsule 1's, ...): for every capsule its
// elastic FEM, and Helfrich bending when its membrane has a bending modulus. What the time step,
// the stable-dt estimate and the diagnostics call.
#include "elastic_fem.hpp"
#include "force_term.hpp"
#include "helfrich_bending.hpp"
#include "nodal_area.hpp"
#include "mesh.hpp"
#include "scene.hpp"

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
  // Capsule c's terms; its triangles are in the global numbering.
  const ElasticFem& elastic(std::size_t c = 0) const { return *capsules_[c].elastic; }
  const HelfrichBending* bending(std::size_t c = 0) const { return capsules_[c].bending; }
  // The law's area term when it is taken on node patches (area_discretisation node), else null.
  const NodalAreaDilation* nodal_area(std::size_t c = 0) const { return capsules_[c].nodal_area; }
  const std::vector<std::unique_ptr<ForceTerm>>& terms() const { return terms_; }
  std::size_t node_count() const { return nodes_; }

 private:
  struct CapsuleTerms {
    const ElasticFem* elastic = nullptr;
    const HelfrichBending* bending = nullptr;
    const NodalAreaDilation* nodal_area = nullptr;
  };
  std::vector<std::unique_ptr<ForceTerm>> terms_;
  std::vector<CapsuleTerms> capsules_;
  std::size_t nodes_ = 0;
};

}  // namespace ghostflow::sim
