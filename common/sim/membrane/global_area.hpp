#pragma once
// A penalty on a capsule's total area, E = (k_A / 2) (A - A0)^2 / A0, the global area constraint
// of red-cell models (Fedosov, Caswell & Karniadakis 2010 keep the total area with one such term
// beside a softer local one). It holds the area as a whole and leaves each triangle free to
// change its own, so it does not lock the membrane's tangential motion the way a stiff local
// area modulus does (the `membrane_area_locking` warning; docs/results.md#the-papers-open-question-k--).
// k_A is `capsule.membrane.global_area_modulus` in units of the law's modulus M, divided by G
// here into units of eta gamma_dot a like the other terms.
#include "sim/membrane/force_term.hpp"
#include "sim/membrane/mesh.hpp"

namespace ghostflow::sim {

class GlobalAreaPenalty final : public ForceTerm {
 public:
  // `reference`: the capsule's mesh at rest in its own numbering (its area is A0); its node n is
  // the run's global node first_node + n. `modulus`: k_A in units of eta gamma_dot a.
  GlobalAreaPenalty(const TriMesh& reference, double modulus, std::size_t first_node = 0);

  std::string name() const override { return "global_area"; }
  void add_forces(const Positions& x, std::vector<Vec3>& force) override;
  double energy(const Positions& x) const override;

  double rest_area() const { return area0_; }
  double area(const Positions& x) const;

 private:
  std::vector<Triangle> tris_;  // in the global numbering
  double modulus_;
  double area0_;
  std::vector<Vec3> grad_;  // dA/dx of the last add_forces
};

}  // namespace ghostflow::sim
