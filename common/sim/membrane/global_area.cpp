#include "sim/membrane/global_area.hpp"

#include "sim/membrane/geometry.hpp"

namespace ghostflow::sim {

GlobalAreaPenalty::GlobalAreaPenalty(const TriMesh& reference, double modulus, std::size_t first_node)
    : tris_(reference.tris), modulus_(modulus), area0_(0) {
  for (auto& t : tris_)
    for (int& v : t) v += int(first_node);
  Positions x(first_node + reference.nodes.size(), Vec3::Zero());
  std::copy(reference.nodes.begin(), reference.nodes.end(), x.begin() + long(first_node));
  area0_ = area(x);
}

double GlobalAreaPenalty::area(const Positions& x) const { return surface_area(x, tris_); }

double GlobalAreaPenalty::energy(const Positions& x) const {
  const double d = area(x) - area0_;
  return 0.5 * modulus_ * d * d / area0_;
}

void GlobalAreaPenalty::add_forces(const Positions& x, std::vector<Vec3>& force) {
  // F_i = -k (A - A0) / A0 dA/dx_i: dA and A in one pass over the triangles, then scaled by the
  // tension they give.
  grad_.assign(x.size(), Vec3::Zero());
  double A = 0;
  for (const auto& t : tris_) {
    const TriangleAreaGradient g = triangle_area_gradient(x[t[0]], x[t[1]], x[t[2]]);
    A += g.area;
    for (int k = 0; k < 3; ++k) grad_[t[k]] += g.grad[std::size_t(k)];
  }
  const double tension = modulus_ * (A - area0_) / area0_;
  for (std::size_t i = 0; i < x.size(); ++i) force[i] -= tension * grad_[i];
}

}  // namespace ghostflow::sim
