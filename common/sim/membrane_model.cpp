#include "membrane_model.hpp"

#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {
namespace {

// Deformation of one element: F (3x2), C = F^T F, and its two invariants.
struct ElementStrain {
  Eigen::Matrix<double, 3, 2> F;
  Eigen::Matrix2d C;
  double I, J;
};

ElementStrain strain_of(const Positions& x, const Triangle& t, const Eigen::Matrix2d& Dm_inv) {
  Eigen::Matrix<double, 3, 2> Ds;
  Ds.col(0) = x[t[1]] - x[t[0]];
  Ds.col(1) = x[t[2]] - x[t[0]];
  ElementStrain s;
  s.F = Ds * Dm_inv;
  s.C = s.F.transpose() * s.F;
  s.I = s.C.trace();
  s.J = std::sqrt(std::max(s.C.determinant(), 0.0));
  return s;
}

}  // namespace

MembraneModel::MembraneModel(const TriMesh& ref, const StrainEnergy& law, int threads)
    : tris_(ref.tris), law_(law), threads_(threads) {
  const std::size_t ne = tris_.size();
  Dm_inv_.resize(ne);
  A0_.resize(ne);
  elem_grad_.resize(ne);
  J_.assign(ne, 1.0);
  node_elems_.resize(ref.nodes.size());
  for (std::size_t e = 0; e < ne; ++e) {
    const Triangle& t = tris_[e];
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
    for (int v = 0; v < 3; ++v) node_elems_[t[v]].emplace_back(int(e), v);
  }
}

void MembraneModel::forces(const Positions& x, std::vector<Vec3>& force) {
  const std::size_t ne = tris_.size();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t e = 0; e < ne; ++e) {
    const ElementStrain s = strain_of(x, tris_[e], Dm_inv_[e]);
    const EnergyDensity w = law_.evaluate(s.I, s.J);
    // dI/dF = 2F; dJ/dF = J F C^-1 = F adj(C) / J.
    Eigen::Matrix2d adjC;
    adjC << s.C(1, 1), -s.C(0, 1), -s.C(1, 0), s.C(0, 0);
    const Eigen::Matrix<double, 3, 2> P = 2.0 * w.W_I * s.F + (w.W_J / s.J) * (s.F * adjC);
    const Eigen::Matrix<double, 3, 2> H = A0_[e] * P * Dm_inv_[e].transpose();
    elem_grad_[e][1] = H.col(0);
    elem_grad_[e][2] = H.col(1);
    elem_grad_[e][0] = -(H.col(0) + H.col(1));
    J_[e] = s.J;
  }
  force.resize(node_elems_.size());
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t n = 0; n < node_elems_.size(); ++n) {
    Vec3 g = Vec3::Zero();
    for (const auto& [e, v] : node_elems_[n]) g += elem_grad_[e][v];
    force[n] = -g;
  }
}

double MembraneModel::energy(const Positions& x) const {
  double E = 0;
  for (std::size_t e = 0; e < tris_.size(); ++e) {
    const ElementStrain s = strain_of(x, tris_[e], Dm_inv_[e]);
    E += A0_[e] * law_.evaluate(s.I, s.J).W;
  }
  return E;
}

}  // namespace ghostflow::sim
