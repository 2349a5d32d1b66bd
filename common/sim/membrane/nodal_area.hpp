#pragma once
// The area-dilation energy of a membrane taken node by node instead of element by element:
//   E = sum_n (K / 2) (A_n - a_n)^2 / a_n,   A_n = (1/3) sum of the areas of n's triangles,
// a_n the same at rest. A stiff local area modulus on flat triangles imposes one constraint per
// triangle, about 2 per node for 3 degrees of freedom, and the tension that enforces them
// oscillates from element to element, which the immersed boundary's velocity does not filter
// exactly: the membrane locks (the `membrane_area_locking` warning;
// docs/results.md#the-papers-open-question-k--). Node patches impose one constraint per node, as a nodal ("F-bar"-like) dilation
// does in solid mechanics, and leave the tangential motion free. `capsule.membrane.
// area_discretisation: "node"` puts the law's area term here (Evans-Skalak's K/2 (J - 1)^2: the
// elastic term then keeps only the shear part mu (I/(2J) - 1)); K in units of eta gamma_dot a.
// Its force derivative is exact, for the implicit steps and the stable-dt estimate.
#include "sim/membrane/force_term.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/nodes_seen.hpp"

#include <array>

namespace ghostflow::sim {

class NodalAreaDilation final : public ForceTerm {
 public:
  // `reference`: the capsule's mesh at rest in its own numbering; its node n is the run's global
  // node first_node + n.
  NodalAreaDilation(const TriMesh& reference, double modulus, std::size_t first_node = 0, int threads = 1);

  std::string name() const override { return "nodal_area"; }
  void add_forces(const Positions& x, std::vector<Vec3>& force) override;
  double energy(const Positions& x) const override;
  // Exact: -H v from the triangles' area gradients and their derivatives (nodal_area.cpp).
  void add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) override;

  // A_n / a_n of every node of this capsule, at x.
  std::vector<double> node_area_ratios(const Positions& x) const;

 private:
  // The patch areas A_ at x (elements in parallel, then a sum per node), unless they are already
  // those of x: the step's force evaluation and its solve's products share them.
  void update_patch_areas(const Positions& x);
  // per_node[n] = (1/3) sum of per_element over node n's triangles.
  void patch_sums(const std::vector<double>& per_element, std::vector<double>& per_node) const;
  // out[node] -= the sum of rows_ over the node's corners: the per-element passes run in parallel
  // and the nodes gather, without atomics (as the elastic term does).
  void gather_rows(std::vector<Vec3>& out) const;

  std::vector<Triangle> tris_;  // in the capsule's own numbering
  std::size_t first_;
  double modulus_;
  int threads_;
  std::vector<double> a0_;  // rest area of each node's patch
  // Node n's corners: node_slot_[node_start_[n] .. node_start_[n + 1]), each 3 e + local vertex.
  std::vector<int> node_start_, node_slot_;
  std::vector<double> A_, t_;             // patch areas (at areas_at_), their change along a direction
  NodesSeen areas_at_;
  std::vector<double> per_element_;       // scratch: areas or their change, per triangle
  std::vector<std::array<Vec3, 3>> rows_;  // scratch: each corner's contribution
};

}  // namespace ghostflow::sim
