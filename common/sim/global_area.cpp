#include "global_area.hpp"

namespace ghostflow::sim {

GlobalAreaPenalty::GlobalAreaPenalty(const TriMesh& reference, double modulus, std::size_t first_node)
    : tris_(reference.tris), modulus_(modulus), area0_(0) {
  for (auto& t : tris_)
    for (int& v : t) v += int(first_node);
  Positions x(first_node + reference.nodes.size(), Vec3::Zero());
  std::copy(reference.nodes.begin(), reference.nodes.end(), x.begin() + long(first_node));
  area0_ = area(x);
}

double GlobalAreaPenalty::area(const Positions& x) const {
  double A = 0;
  for (const auto& t : tris_) A += 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
  return A;
}

double GlobalAreaPenalty::energy(const Positions& x) const {
  const double d = area(x) - area0_;
  return 0.5 * modulus_ * d * d / area0_;
}

void GlobalAreaPenalty::add_forces(const Positions& x, std::vector<Vec3>& force) {
  // F_i = -k (A - A0) / A0 dA/dx_i, with a triangle's dA/dx_a = (1/2) n^ x (x_c - x_b) for its
  // corners (a, b, c) in order (n^ its unit normal): dA and A in one pass over the triangles,
  // then scaled by the tension they give.
  grad_.assign(x.size(), Vec3::Zero());
  double A = 0;
  for (const auto& t : tris_) {
    const Vec3 n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
    const double norm = n.norm();
    A += 0.5 * norm;
    if (!(norm > 0)) continue;
    const Vec3 nh = n / norm;
    for (int k = 0; k < 3; ++k) grad_[t[k]] += 0.5 * nh.cross(x[t[(k + 2) % 3]] - x[t[(k + 1) % 3]]);
  }
  const double tension = modulus_ * (A - area0_) / area0_;
  for (std::size_t i = 0; i < x.size(); ++i) force[i] -= tension * grad_[i];
}

}  // namespace ghostflow::sim
