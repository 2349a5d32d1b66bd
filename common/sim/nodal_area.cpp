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

}  // namespace ghostflow::sim
