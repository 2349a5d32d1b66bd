#include "elastic_fem.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {
namespace {

using Mat32 = Eigen::Matrix<double, 3, 2>;

// Deformation of one element: F (3x2), C = F^T F, and its two invariants.
struct ElementStrain {
  Mat32 F;
  Eigen::Matrix2d C;
  double I, J;
};

ElementStrain strain_of(const Positions& x, const Triangle& t, const Eigen::Matrix2d& Dm_inv) {
  Mat32 Ds;
  Ds.col(0) = x[t[1]] - x[t[0]];
  Ds.col(1) = x[t[2]] - x[t[0]];
  ElementStrain s;
  s.F = Ds * Dm_inv;
  s.C = s.F.transpose() * s.F;
  s.I = s.C.trace();
  s.J = std::sqrt(std::max(s.C.determinant(), 0.0));
  return s;
}

Eigen::Matrix2d adjugate(const Eigen::Matrix2d& C) {
  Eigen::Matrix2d a;
  a << C(1, 1), -C(0, 1), -C(1, 0), C(0, 0);
  return a;
}

// Nodal gradient rows of an element from dE/dDs = A0 P Dm^-T: vertices 1 and 2 get the columns,
// vertex 0 minus their sum.
void store_rows(std::array<Vec3, 3>& rows, const Mat32& dE_dDs) {
  rows[1] = dE_dDs.col(0);
  rows[2] = dE_dDs.col(1);
  rows[0] = -(rows[1] + rows[2]);
}

}  // namespace

ElasticFem::ElasticFem(const TriMesh& ref, const StrainEnergy& law, int threads, std::size_t first_node)
    : law_(law), threads_(threads), first_(first_node) {
  const std::size_t ne = ref.tris.size();
  tris_.resize(ne);
  Dm_inv_.resize(ne);
  A0_.resize(ne);
  elem_grad_.resize(ne);
  J_.assign(ne, 1.0);
  std::vector<std::vector<int>> slots(ref.nodes.size());
  for (std::size_t e = 0; e < ne; ++e) {
    const Triangle& t = ref.tris[e];
    const Vec3 e1 = ref.nodes[t[1]] - ref.nodes[t[0]];
    const Vec3 e2 = ref.nodes[t[2]] - ref.nodes[t[0]];
    const Vec3 n = e1.cross(e2);
    if (!(n.norm() > 0)) throw std::invalid_argument("degenerate reference element");
    const Vec3 a = e1.normalized();
    const Vec3 b = n.normalized().cross(a);
    Eigen::Matrix2d Dm;
    Dm << e1.dot(a), e2.dot(a), e1.dot(b), e2.dot(b);
    Dm_inv_[e] = Dm.inverse();
    A0_[e] = 0.5 * std::abs(Dm.determinant());
    total_A0_ += A0_[e];
    for (int v = 0; v < 3; ++v) {
      slots[t[v]].push_back(int(3 * e + v));
      tris_[e][v] = int(first_ + t[v]);
    }
  }
  node_start_.assign(1, 0);
  for (const auto& s : slots) {
    node_slot_.insert(node_slot_.end(), s.begin(), s.end());
    node_start_.push_back(int(node_slot_.size()));
  }
}

void ElasticFem::add_forces(const Positions& x, std::vector<Vec3>& force) {
  const std::size_t ne = tris_.size();
  // One contiguous range of elements per thread, as a static schedule would give.
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    element_gradients(ne * me / threads, ne * (me + 1) / threads, x);
  }
  gather(force);
}

void ElasticFem::element_gradients(std::size_t begin, std::size_t end, const Positions& x) {
  for (std::size_t e = begin; e < end; ++e) {
    const ElementStrain s = strain_of(x, tris_[e], Dm_inv_[e]);
    const EnergyDensity w = law_.evaluate(s.I, s.J);
    // dI/dF = 2F; dJ/dF = J F C^-1 = F adj(C) / J.
    const Mat32 P = 2.0 * w.W_I * s.F + (w.W_J / s.J) * (s.F * adjugate(s.C));
    store_rows(elem_grad_[e], A0_[e] * P * Dm_inv_[e].transpose());
    J_[e] = s.J;
  }
}

ElasticFem::ElementLinearisation ElasticFem::linearise(const Positions& x, std::size_t e) const {
  const ElementStrain s = strain_of(x, tris_[e], Dm_inv_[e]);
  const EnergyDensity w = law_.evaluate(s.I, s.J);
  ElementLinearisation L;
  L.F = s.F;
  L.adjC = adjugate(s.C);
  L.FadjC = s.F * L.adjC;
  L.invJ = 1 / s.J;
  L.W_I = w.W_I;
  L.W_II = w.W_II;
  L.W_IJ = w.W_IJ;
  L.W_JJ = w.W_JJ;
  L.c = w.W_J / s.J;
  return L;
}

namespace {

// The derivative of an element's energy gradient rows along the edge-matrix change dDs (the
// directional derivative of P = 2 W_I F + c F adj(C), c = W_J / J, then A0 dP Dm^-T).
Mat32 gradient_derivative(const ElasticFem::ElementLinearisation& L, const Eigen::Matrix2d& Dm_inv, double A0,
                          const Mat32& dDs) {
  const Mat32 dF = dDs * Dm_inv;
  const Eigen::Matrix2d dC = dF.transpose() * L.F + L.F.transpose() * dF;
  const double dI = 2.0 * (L.F.array() * dF.array()).sum();
  const double dJ = (L.FadjC.array() * dF.array()).sum() * L.invJ;  // dJ/dF = F adj(C) / J
  const double dW_I = L.W_II * dI + L.W_IJ * dJ;
  const double dW_J = L.W_IJ * dI + L.W_JJ * dJ;
  const double dc = (dW_J - L.c * dJ) * L.invJ;
  const Mat32 dP = 2.0 * dW_I * L.F + 2.0 * L.W_I * dF + dc * L.FadjC + L.c * (dF * L.adjC + L.F * adjugate(dC));
  return A0 * dP * Dm_inv.transpose();
}

}  // namespace

void ElasticFem::add_hessian_entries(const Positions& x, double scale, std::vector<Eigen::Triplet<double>>& entries) const {
  entries.reserve(entries.size() + 81 * tris_.size());
  for (std::size_t e = 0; e < tris_.size(); ++e) {
    const Triangle& t = tris_[e];
    const ElementLinearisation L = linearise(x, e);
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) {
        // A unit move of vertex v along axis c changes the edge matrix Ds = [x1 - x0, x2 - x0].
        Mat32 dDs = Mat32::Zero();
        const double d0 = v == 1 ? 1.0 : v == 0 ? -1.0 : 0.0, d1 = v == 2 ? 1.0 : v == 0 ? -1.0 : 0.0;
        dDs(c, 0) = d0;
        dDs(c, 1) = d1;
        std::array<Vec3, 3> rows;
        store_rows(rows, gradient_derivative(L, Dm_inv_[e], A0_[e], dDs));
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k)
            entries.emplace_back(3 * t[r] + k, 3 * t[v] + c, scale * rows[r][k]);
      }
  }
}

void ElasticFem::add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) {
  const std::size_t ne = tris_.size(), nn = node_count();
  // A Krylov solve (or the power iteration) asks for many products at one x: the strain and the
  // law's derivatives there are kept, with a copy of this capsule's nodes to tell when x moved.
  const bool fresh = linearised_at_.same(x, first_, nn);
  if (!fresh) {
    linearised_at_.remember(x, first_, nn);
    lin_.resize(ne);
  }
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    element_gradient_derivatives(ne * me / threads, ne * (me + 1) / threads, x, v, !fresh);
  }
  gather(out);
}

void ElasticFem::element_gradient_derivatives(std::size_t begin, std::size_t end, const Positions& x,
                                              const std::vector<Vec3>& v, bool relinearise) {
  for (std::size_t e = begin; e < end; ++e) {
    if (relinearise) lin_[e] = linearise(x, e);
    const Triangle& t = tris_[e];
    Mat32 dDs;
    dDs.col(0) = v[t[1]] - v[t[0]];
    dDs.col(1) = v[t[2]] - v[t[0]];
    store_rows(elem_grad_[e], gradient_derivative(lin_[e], Dm_inv_[e], A0_[e], dDs));
  }
}

void ElasticFem::gather(std::vector<Vec3>& out) const {
  const std::size_t nn = node_count();
  const Vec3* rows = elem_grad_.front().data();  // 3 rows per element, contiguous
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t n = 0; n < nn; ++n) {
    Vec3 g = Vec3::Zero();
    for (int k = node_start_[n]; k < node_start_[n + 1]; ++k) g += rows[node_slot_[k]];
    out[first_ + n] -= g;  // the force is minus the energy gradient
  }
}

double ElasticFem::energy(const Positions& x) const {
  double E = 0;
  for (std::size_t e = 0; e < tris_.size(); ++e) {
    const ElementStrain s = strain_of(x, tris_[e], Dm_inv_[e]);
    E += A0_[e] * law_.evaluate(s.I, s.J).W;
  }
  return E;
}

}  // namespace ghostflow::sim
