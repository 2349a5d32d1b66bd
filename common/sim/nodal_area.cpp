#include "nodal_area.hpp"

#include <stdexcept>

namespace ghostflow::sim {

namespace {
double triangle_area(const Positions& x, const Triangle& t, std::size_t first) {
  return 0.5 * (x[first + t[1]] - x[first + t[0]]).cross(x[first + t[2]] - x[first + t[0]]).norm();
}
}  // namespace

NodalAreaDilation::NodalAreaDilation(const TriMesh& reference, double modulus, std::size_t first_node)
    : tris_(reference.tris), first_(first_node), modulus_(modulus) {
  a0_.assign(reference.nodes.size(), 0.0);
  for (const auto& t : tris_) {
    const double A = triangle_area(reference.nodes, t, 0);
    for (const int v : t) a0_[std::size_t(v)] += A / 3;
  }
  for (const double a : a0_)
    if (!(a > 0)) throw std::invalid_argument("NodalAreaDilation: a node without area");
}

void NodalAreaDilation::node_areas(const Positions& x, std::vector<double>& A) const {
  A.assign(a0_.size(), 0.0);
  for (const auto& t : tris_) {
    const double Ae = triangle_area(x, t, first_);
    for (const int v : t) A[std::size_t(v)] += Ae / 3;
  }
}

std::vector<double> NodalAreaDilation::node_area_ratios(const Positions& x) const {
  std::vector<double> A;
  node_areas(x, A);
  for (std::size_t n = 0; n < A.size(); ++n) A[n] /= a0_[n];
  return A;
}

double NodalAreaDilation::energy(const Positions& x) const {
  std::vector<double> A;
  node_areas(x, A);
  double E = 0;
  for (std::size_t n = 0; n < A.size(); ++n) E += 0.5 * modulus_ * (A[n] - a0_[n]) * (A[n] - a0_[n]) / a0_[n];
  return E;
}

void NodalAreaDilation::add_forces(const Positions& x, std::vector<Vec3>& force) {
  // dE/dX = sum_n K (A_n / a_n - 1) dA_n/dX = sum_e c_e dA_e/dX with c_e = (K/3) sum over the
  // element's nodes of (A_n / a_n - 1), and a triangle's dA/dx_a = (1/2) n^ x (x_c - x_b) for its
  // corners (a, b, c) in order (n^ its unit normal).
  node_areas(x, A_);
  for (auto& t : tris_) {
    double c = 0;
    for (const int v : t) c += A_[std::size_t(v)] / a0_[std::size_t(v)] - 1;
    c *= modulus_ / 3;
    const Vec3& x0 = x[first_ + t[0]];
    const Vec3& x1 = x[first_ + t[1]];
    const Vec3& x2 = x[first_ + t[2]];
    const Vec3 n = (x1 - x0).cross(x2 - x0);
    const double norm = n.norm();
    if (!(norm > 0)) continue;
    const Vec3 nh = n / norm;
    force[first_ + t[0]] -= c * 0.5 * nh.cross(x2 - x1);
    force[first_ + t[1]] -= c * 0.5 * nh.cross(x0 - x2);
    force[first_ + t[2]] -= c * 0.5 * nh.cross(x1 - x0);
  }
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
  node_areas(x, A_);
  t_.assign(a0_.size(), 0.0);
  for (const auto& t : tris_) {
    const Vec3& x0 = x[first_ + t[0]];
    const Vec3 e1 = x[first_ + t[1]] - x0, e2 = x[first_ + t[2]] - x0;
    const Vec3 N = e1.cross(e2);
    const double norm = N.norm();
    if (!(norm > 0)) continue;
    const Vec3 dN = (v[first_ + t[1]] - v[first_ + t[0]]).cross(e2) + e1.cross(v[first_ + t[2]] - v[first_ + t[0]]);
    const double s = 0.5 * N.dot(dN) / norm;
    for (const int k : t) t_[std::size_t(k)] += s / 3;
  }
  for (const auto& t : tris_) {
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
    if (!(norm > 0)) continue;
    const Vec3 nh = N / norm;
    const Vec3 dN = (*q[1] - *q[0]).cross(*p[2] - *p[0]) + (*p[1] - *p[0]).cross(*q[2] - *q[0]);
    const Vec3 dnh = (dN - nh * nh.dot(dN)) / norm;
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, cc = (a + 2) % 3;
      const Vec3 edge = *p[cc] - *p[b], dedge = *q[cc] - *q[b];
      const Vec3 grad = 0.5 * nh.cross(edge);
      const Vec3 dgrad = 0.5 * (dnh.cross(edge) + nh.cross(dedge));
      out[first_ + t[a]] -= d * grad + c * dgrad;
    }
  }
}

}  // namespace ghostflow::sim
