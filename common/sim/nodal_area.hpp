#pragma once
// The area-dilation energy of a membrane taken node by node instead of element by element:
//   E = sum_n (K / 2) (A_n - a_n)^2 / a_n,   A_n = (1/3) sum of the areas of n's triangles,
// a_n the same at rest. A stiff local area modulus on flat triangles imposes one constraint per
// triangle, about 2 per node for 3 degrees of freedom, and the tension that enforces them
// oscillates from element to element, which the immersed boundary's velocity does not filter
// exactly: the membrane locks (the `membrane_area_locking` warning; README, "The paper's open
// question"). Node patches impose one constraint per node, as a nodal ("F-bar"-like) dilation
// does in solid mechanics, and leave the tangential motion free. `capsule.membrane.
// area_discretisation: "node"` puts the law's area term here (Evans-Skalak's K/2 (J - 1)^2: the
// elastic term then keeps only the shear part mu (I/(2J) - 1)); K in units of eta gamma_dot a.
// Its force derivative is exact, for the implicit steps and the stable-dt estimate.
#include "force_term.hpp"
#include "mesh.hpp"

namespace ghostflow::sim {

class NodalAreaDilation final : public ForceTerm {
 public:
  // `reference`: the capsule's mesh at rest in its own numbering; its node n is the run's global
  // node first_node + n.
  NodalAreaDilation(const TriMesh& reference, double modulus, std::size_t first_node = 0);

  std::string name() const override { return "nodal_area"; }
  void add_forces(const Positions& x, std::vector<Vec3>& force) override;
  double energy(const Positions& x) const override;
  // Exact: -H v from the triangles' area gradients and their derivatives (nodal_area.cpp).
  void add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) override;

  // A_n / a_n of every node of this capsule, at x.
  std::vector<double> node_area_ratios(const Positions& x) const;

 private:
  void node_areas(const Positions& x, std::vector<double>& A) const;

  std::vector<Triangle> tris_;  // in the capsule's own numbering
  std::size_t first_;
  double modulus_;
  std::vector<double> a0_;  // rest area of each node's patch
  std::vector<double> A_;   // scratch: current patch areas
  std::vector<double> t_;   // scratch: the patch areas' change along a direction
};

}  // namespace ghostflow::sim
