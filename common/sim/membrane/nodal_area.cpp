#include "sim/membrane/nodal_area.hpp"

#include "sim/membrane/geometry.hpp"
#include "sim/membrane/mesh_topology.hpp"

#include <omp.h>

#include <stdexcept>
#include <utility>

namespace ghostflow::sim {

namespace {

double area_of(const Positions& x, const Triangle& t, std::size_t first) {
  return triangle_area(x[first + t[0]], x[first + t[1]], x[first + t[2]]);
}

}  // namespace

NodalAreaDilation::NodalAreaDilation(const TriMesh& reference, double modulus, std::size_t first_node, int threads)
    : tris_(reference.tris), first_(first_node), modulus_(modulus), threads_(std::max(1, threads)) {
  const std::size_t nn = reference.nodes.size(), ne = tris_.size();
  a0_.assign(nn, 0.0);
  for (std::size_t e = 0; e < ne; ++e) {
    const double A = area_of(reference.nodes, tris_[e], 0);
    for (int v = 0; v < 3; ++v) a0_[std::size_t(tris_[e][v])] += A / 3;
  }
  for (const double a : a0_)
    if (!(a > 0)) throw std::invalid_argument("NodalAreaDilation: a node without area");
  CornerSlots corners = corner_slots(tris_, nn);
  node_start_ = std::move(corners.start);
  node_slot_ = std::move(corners.slot);
  per_element_.resize(ne);
  rows_.resize(ne);
}

void NodalAreaDilation::patch_sums(const std::vector<double>& per_element, std::vector<double>& per_node) const {
  const std::size_t nn = a0_.size();
  per_node.resize(nn);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t n = 0; n < nn; ++n) {
    double s = 0;
    for (int k = node_start_[n]; k < node_start_[n + 1]; ++k) s += per_element[std::size_t(node_slot_[k] / 3)];
    per_node[n] = s / 3;
  }
}

void NodalAreaDilation::gather_rows(std::vector<Vec3>& out) const {
  const std::size_t nn = a0_.size();
  const Vec3* rows = rows_.front().data();  // 3 rows per element, contiguous
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t n = 0; n < nn; ++n) {
    Vec3 g = Vec3::Zero();
    for (int k = node_start_[n]; k < node_start_[n + 1]; ++k) g += rows[node_slot_[k]];
    out[first_ + n] -= g;
  }
}

void NodalAreaDilation::update_patch_areas(const Positions& x) {
  if (areas_at_.same(x, first_, a0_.size())) return;
  const std::size_t ne = tris_.size();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t e = 0; e < ne; ++e) per_element_[e] = area_of(x, tris_[e], first_);
  patch_sums(per_element_, A_);
  areas_at_.remember(x, first_, a0_.size());
}

std::vector<double> NodalAreaDilation::node_area_ratios(const Positions& x) const {
  std::vector<double> A(a0_.size(), 0.0);
  for (const auto& t : tris_) {
    const double Ae = area_of(x, t, first_);
    for (const int v : t) A[std::size_t(v)] += Ae / 3;
  }
  for (std::size_t n = 0; n < A.size(); ++n) A[n] /= a0_[n];
  return A;
}

double NodalAreaDilation::energy(const Positions& x) const {
  const std::vector<double> j = node_area_ratios(x);
  double E = 0;
  for (std::size_t n = 0; n < j.size(); ++n) E += 0.5 * modulus_ * a0_[n] * (j[n] - 1) * (j[n] - 1);
  return E;
}

void NodalAreaDilation::add_forces(const Positions& x, std::vector<Vec3>& force) {
  // dE/dX = sum_n K (A_n / a_n - 1) dA_n/dX = sum_e c_e dA_e/dX with c_e = (K/3) sum over the
  // element's nodes of (A_n / a_n - 1), and a triangle's dA/dx_a = (1/2) n^ x (x_c - x_b) for its
  // corners (a, b, c) in order (n^ its unit normal). Elements in parallel, then a gather per node.
  update_patch_areas(x);
  const std::size_t ne = tris_.size();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t e = 0; e < ne; ++e) {
    const Triangle& t = tris_[e];
    double c = 0;
    for (const int v : t) c += A_[std::size_t(v)] / a0_[std::size_t(v)] - 1;
    c *= modulus_ / 3;
    const TriangleAreaGradient g = triangle_area_gradient(x[first_ + t[0]], x[first_ + t[1]], x[first_ + t[2]]);
    rows_[e] = {c * g.grad[0], c * g.grad[1], c * g.grad[2]};
  }
  gather_rows(force);
}

void NodalAreaDilation::add_force_derivative(const Positions& x, const std::vector<Vec3>& v,
                                             std::vector<Vec3>& out) {
  // With A_n = (1/3) sum_{e at n} A_e, the Hessian of E = sum_n K/(2 a_n) (A_n - a_n)^2 along v is
  //   H v = sum_e [ d_e grad A_e + c_e (grad^2 A_e) v ],
  //   c_e = (K/3) sum_{n in e} (A_n / a_n - 1),   d_e = (K/3) sum_{n in e} t_n / a_n,
  //   t_n = (1/3) sum_{e at n} grad A_e . v  (the patch area's change along v).
  // For a triangle with N = (x1 - x0) x (x2 - x0) and n^ = N/|N|: grad_a A = (1/2) n^ x (x_c - x_b),
  // dN = (v1 - v0) x (x2 - x0) + (x1 - x0) x (v2 - v0), grad A . v = n^ . dN / 2, and the change
  // of grad_a A along v is (1/2) [dn^ x (x_c - x_b) + n^ x (v_c - v_b)], dn^ = (dN - n^ (n^ . dN)) / |N|.
  update_patch_areas(x);
  const std::size_t ne = tris_.size();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t e = 0; e < ne; ++e) {
    const Triangle& t = tris_[e];
    const Vec3& x0 = x[first_ + t[0]];
    const Vec3 e1 = x[first_ + t[1]] - x0, e2 = x[first_ + t[2]] - x0;
    const Vec3 N = e1.cross(e2);
    const double norm = N.norm();
    const Vec3 dN = (v[first_ + t[1]] - v[first_ + t[0]]).cross(e2) + e1.cross(v[first_ + t[2]] - v[first_ + t[0]]);
    per_element_[e] = norm > 0 ? 0.5 * N.dot(dN) / norm : 0.0;
  }
  patch_sums(per_element_, t_);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t e = 0; e < ne; ++e) {
    const Triangle& t = tris_[e];
    double c = 0, d = 0;
    for (const int k : t) {
      c += A_[std::size_t(k)] / a0_[std::size_t(k)] - 1;
      d += t_[std::size_t(k)] / a0_[std::size_t(k)];
    }
    c *= modulus_ / 3;
    d *= modulus_ / 3;
    const Vec3* p[3] = {&x[first_ + t[0]], &x[first_ + t[1]], &x[first_ + t[2]]};
    const Vec3* q[3] = {&v[first_ + t[0]], &v[first_ + t[1]], &v[first_ + t[2]]};
    const Vec3 N = (*p[1] - *p[0]).cross(*p[2] - *p[0]);
    const double norm = N.norm();
    if (!(norm > 0)) {
      rows_[e] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      continue;
    }
    const Vec3 nh = N / norm;
    const Vec3 dN = (*q[1] - *q[0]).cross(*p[2] - *p[0]) + (*p[1] - *p[0]).cross(*q[2] - *q[0]);
    const Vec3 dnh = (dN - nh * nh.dot(dN)) / norm;
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, cc = (a + 2) % 3;
      const Vec3 edge = *p[cc] - *p[b], dedge = *q[cc] - *q[b];
      rows_[e][std::size_t(a)] = d * 0.5 * nh.cross(edge) + c * 0.5 * (dnh.cross(edge) + nh.cross(dedge));
    }
  }
  gather_rows(out);
}

}  // namespace ghostflow::sim
