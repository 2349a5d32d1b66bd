#pragma once
// Finite-element membrane of flat triangles (Charrier et al.; Shrivastava & Tang). Each element
// keeps its own reference shape: the 2x2 edge matrix Dm in an orthonormal frame of its reference
// plane, and A0 = |det Dm|/2. The in-plane deformation gradient of a deformed element is the 3x2
// matrix F = Ds Dm^-1 (Ds = current edge vectors), so rigid motions and out-of-plane rotation of
// the element never produce strain. The nodal forces are the exact derivative of the discrete
// energy E = sum_e A0 W(I, J) (virtual work): F_node = -dE/dX, which is what the fluid receives.
#include "mesh.hpp"
#include "strain_energy.hpp"

#include <Eigen/Dense>

namespace ghostflow::sim {

class MembraneModel {
 public:
  MembraneModel(const TriMesh& reference, const StrainEnergy& law, int threads = 1);

  // force[n] = -dE/dX_n (the force the membrane exerts on the fluid). Also refreshes area_ratio().
  void forces(const Positions& x, std::vector<Vec3>& force);
  double energy(const Positions& x) const;
  // Area ratio J = E/E0 of every element from the last forces() call.
  const std::vector<double>& area_ratio() const { return J_; }
  const std::vector<double>& reference_areas() const { return A0_; }
  const std::vector<Triangle>& triangles() const { return tris_; }
  double reference_area() const { return total_A0_; }
  std::size_t node_count() const { return node_elems_.size(); }
  const StrainEnergy& law() const { return law_; }

 private:
  std::vector<Triangle> tris_;
  std::vector<Eigen::Matrix2d> Dm_inv_;
  std::vector<double> A0_;
  double total_A0_ = 0;
  StrainEnergy law_;
  int threads_;
  // Per-element nodal energy gradients, gathered per node through node_elems_ so that the
  // element loop and the node loop both run in parallel without atomics.
  std::vector<std::array<Vec3, 3>> elem_grad_;
  std::vector<std::vector<std::pair<int, int>>> node_elems_;  // (element, local vertex)
  std::vector<double> J_;
};

}  // namespace ghostflow::sim
