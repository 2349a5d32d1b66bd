#pragma once
// Helfrich bending of the membrane, E = (kappa/2) sum over nodes of A_i (2 H_i - c0)^2, with the
// mean-curvature normal of Meyer, Desbrun, Schroder & Barr (2003):
//   L_i = (1/2) sum over the edges ij of (cot a_ij + cot b_ij) (x_i - x_j)     (= 2 H_i n_i A_i)
//   A_i = the mixed Voronoi area of node i (Voronoi cells of non-obtuse triangles; A_t/2 at an
//         obtuse angle, A_t/4 at the other two corners of an obtuse triangle)
//   2 H_i = L_i . nu_i / A_i, nu_i the unit area-weighted normal (sign: positive where convex)
// A sphere of radius R has 2H = 2/R and energy 8 pi kappa whatever R. The forces are the exact
// derivative of this discrete energy (cotangent, area and normal gradients), so they conserve
// momentum and angular momentum and agree with finite differences of the energy.
//
// Why Meyer's operator and not Julicher's edge form (l_e theta_e over barycentric areas): our
// cubed-sphere meshes split each quad along a diagonal, so their triangles are nearly right-angled
// with edges of two lengths. There the edge form still gives a sphere's energy to 0.04 % at n = 36,
// but its pointwise 2H scatters between 0.75 and 1.5 times 2/R at every resolution and its force on
// an exact sphere (zero in the continuum) grows like n^2 (4,800 kappa/R^3 per unit area at n = 36).
// The cotangent operator over Voronoi areas gives 2H within 1e-4 and a force that stays below
// 0.5 kappa/R^3 (its rms falling with n). Both were measured (docs/method.md#bending).
#include "sim/membrane/force_term.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/scene.hpp"
#include "sim/target_clones.hpp"

#include <array>

namespace ghostflow::sim {

// kappa in units of eta*gamma_dot*a^3 (the membrane's kb = kappa/(M a^2) over G) and c0 in 1/a.
struct BendingModulus {
  double kappa = 0;
  double c0 = 0;
};
BendingModulus bending_in_flow_units(const MembraneSpec& m);

class HelfrichBending final : public ForceTerm {
 public:
  // `reference`: the capsule's mesh (closed, outward oriented) in its own numbering; its node n is
  // the run's global node first_node + n.
  HelfrichBending(const TriMesh& reference, const BendingModulus& modulus, int threads = 1, std::size_t first_node = 0);

  std::string name() const override { return "bending"; }
  void add_forces(const Positions& x, std::vector<Vec3>& force) override;
  double energy(const Positions& x) const override;

  // 2 H_i at every node of the capsule (local numbering), from the positions: for tests and
  // diagnostics (a membrane wrinkling at the mesh scale shows as an oscillating 2H).
  std::vector<double> mean_curvature_2H(const Positions& x) const;
  const BendingModulus& modulus() const { return modulus_; }

  // Per-triangle and per-node quantities of one configuration (public for the implementation's
  // helpers; not an interface).
  struct Geometry {
    std::vector<std::array<double, 3>> area_part;  // each corner's share of the mixed area
    std::vector<std::array<Vec3, 3>> L_part;       // each corner's share of L_i
    std::vector<Vec3> normal;                      // (x_b - x_a) x (x_c - x_a), twice the area
    std::vector<double> voronoi;                   // 1 where no corner is obtuse, else 0
    std::vector<std::array<double, 3>> corner_share;  // of an obtuse triangle's area (1/2, 1/4), else 0
    std::vector<Vec3> L, nu;                       // per node: L_i and the unit normal
    std::vector<double> area, normal_norm, twoH;   // per node: A_i, |N_i|, 2 H_i
  };

 private:
  void measure(const Positions& x, Geometry& g) const;
  // The per-triangle loops of measure() and add_forces() over triangles [begin, end): compiled
  // twice (target_clones), for the project's baseline and for x86-64-v3 (AVX2, FMA).
  GHOSTFLOW_TARGET_CLONES void measure_triangles(std::size_t begin, std::size_t end,
                                                                           const Positions& x, Geometry& g) const;
  GHOSTFLOW_TARGET_CLONES void triangle_gradients(std::size_t begin, std::size_t end,
                                                                            const Positions& x, const Geometry& g);

  BendingModulus modulus_;
  int threads_;
  std::size_t first_;
  std::size_t nodes_;
  std::vector<Triangle> tris_;  // global numbering
  // Node -> its (triangle, corner) slots, 3 t + corner, as a flat list (CSR): node n's are
  // slot_[slot_start_[n] .. slot_start_[n + 1]). The gather that lets every loop run in parallel
  // without atomics.
  std::vector<int> slot_start_, slot_;
  std::vector<int> grad_slot_;  // the same slots as entries of grad_x_ (v * triangles + t)
  // Per corner v of triangle t, entry v * triangles + t: the coordinate offset 3 node of its
  // node in the run's positions, and its node's index in this capsule (for p, q, c).
  std::vector<int> corner_offset_, corner_local_;
  // Scratch, kept between calls so that a step allocates nothing (energy() is logically const).
  mutable Geometry geom_;
  // Each triangle's energy gradient at its corners by component, entry v * triangles + t.
  std::vector<double> grad_x_, grad_y_, grad_z_;
  std::vector<Vec3> p_, q_;
  std::vector<double> c_;
};

}  // namespace ghostflow::sim
