#pragma once
// The elastic term of the membrane: a finite-element membrane of flat triangles (Charrier et al.;
// Shrivastava & Tang). Each element keeps its own reference shape: the 2x2 edge matrix Dm in an
// orthonormal frame of its reference plane, and A0 = |det Dm|/2. The in-plane deformation
// gradient of a deformed element is the 3x2 matrix F = Ds Dm^-1 (Ds = current edge vectors), so
// rigid motions and out-of-plane rotation of the element never produce strain. The nodal forces
// are the exact derivative of the discrete energy E = sum_e A0 W(I, J) (virtual work):
// F_node = -dE/dX, which is what the fluid receives; the force derivative -H v is exact too (the
// law's second derivatives), not a difference quotient.
#include "sim/membrane/force_term.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/nodes_seen.hpp"
#include "sim/membrane/strain_energy.hpp"
#include "sim/target_clones.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <span>

namespace ghostflow::sim {

class ElasticFem final : public ForceTerm {
 public:
  // `reference`: the capsule's undeformed mesh, in its own node numbering; its node n is the
  // run's global node first_node + n.
  ElasticFem(const TriMesh& reference, const StrainEnergy& law, int threads = 1, std::size_t first_node = 0);

  std::string name() const override { return "elastic"; }
  // Also refreshes area_ratio().
  void add_forces(const Positions& x, std::vector<Vec3>& force) override;
  double energy(const Positions& x) const override;
  void add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) override;

  // The Hessian of this term's energy at x, as (row, column, value) entries over the global
  // coordinates 3 node + component, each entry times `scale` (duplicates are summed by the sparse
  // matrix that takes them). Exact, from the laws' second derivatives: for the implicit step's
  // preconditioner.
  void add_hessian_entries(const Positions& x, double scale, std::vector<Eigen::Triplet<double>>& entries) const;

  // Area ratio J = E/E0 of every element from the last add_forces() call.
  std::span<const double> area_ratio() const { return {J_.data(), tris_.size()}; }
  const std::vector<double>& reference_areas() const { return A0_; }
  // Triangles in the run's global node numbering.
  const std::vector<Triangle>& triangles() const { return tris_; }
  double reference_area() const { return total_A0_; }
  std::size_t node_count() const { return node_start_.size() - 1; }
  std::size_t first_node() const { return first_; }
  const StrainEnergy& law() const { return law_; }

  // What the force derivative of one element needs of its state at x (P = 2 W_I F + c F adj(C),
  // c = W_J / J): the same for every direction, so computed once per x. F by column, C = F^T F.
  struct ElementState {
    double f0[3], f1[3], C00, C01, C11, invJ, W_I, W_II, W_IJ, W_JJ, c;
  };
  // The states of all elements, by entry (structure of arrays, padded like the frames), so that
  // the derivative loop vectorises across elements as the force loop does.
  struct Linearisation {
    std::vector<double> f0x, f0y, f0z, f1x, f1y, f1z, C00, C01, C11, invJ, W_I, W_II, W_IJ, W_JJ, c;
    void resize(std::size_t n);
    void set(std::size_t e, const ElementState& s);
  };

  // The reference frames in structure-of-arrays form, padded to whole vectors of kLanes elements
  // with copies of the last element of zero area (their rows are never gathered): the element
  // loop then runs across elements, kLanes at a time, without a scalar remainder, so its result
  // does not depend on how the elements are split between threads.
  static constexpr std::size_t kLanes = 4;
  struct Frames {
    std::size_t count = 0;  // elements, padding included
    std::vector<int> o0, o1, o2;  // 3 x the run's node index of each vertex: coordinate offsets
    std::vector<double> d00, d01, d10, d11, A0;  // Dm^-1 by entry; A0 = 0 in the padding
    Eigen::Matrix2d dm_inv(std::size_t e) const;
  };

 private:
  ElementState state_of(const Positions& x, std::size_t e) const;
  // The derivative rows of elements [begin, end) (whole vectors) along v, from the kept
  // linearisation: the implicit steps' hot loop, vectorised across elements and compiled twice
  // like element_gradients.
  GHOSTFLOW_TARGET_CLONES void element_gradient_derivatives(std::size_t begin,
                                                                                       std::size_t end,
                                                                                       const std::vector<Vec3>& v);
  // Adds minus the per-element gradient rows into out, node by node (gather, no atomics).
  void gather(std::vector<Vec3>& out) const;
  // The energy gradient rows of elements [begin, end) (whole vectors), and their area ratios:
  // the hot loop, vectorised across elements and compiled twice (target_clones) for the
  // project's baseline and for x86-64-v3 (AVX2, FMA).
  GHOSTFLOW_TARGET_CLONES void element_gradients(std::size_t begin, std::size_t end,
                                                                           const Positions& x);

  std::vector<Triangle> tris_;
  Frames frames_;
  std::vector<double> A0_;
  double total_A0_ = 0;
  StrainEnergy law_;
  int threads_;
  std::size_t first_ = 0;
  // Per-element nodal energy gradients (or their derivative along a direction), gathered per node
  // so that the element loop and the node loop both run in parallel without atomics. One array
  // per component; vertex v of element e is entry v * frames_.count + e. The gather list is flat
  // (CSR): node n's entries are node_slot_[node_start_[n] .. node_start_[n + 1]).
  std::vector<double> grad_x_, grad_y_, grad_z_;
  std::vector<int> node_start_, node_slot_;
  std::vector<double> J_;  // padded like the frames
  // The linearisation of the last add_force_derivative() call and the nodes it was made at.
  Linearisation lin_;
  NodesSeen linearised_at_;
};

}  // namespace ghostflow::sim
