// Global measures of a closed oriented membrane.
#include "sim/membrane/geometry.hpp"

#include <Eigen/Geometry>

namespace ghostflow::sim {

namespace {

// Volume and centroid integrals are translation invariant for a closed surface; measuring
// positions from a node of the mesh instead of the box origin avoids cancellation when the
// capsule has drifted far from the origin.
Vec3 reference_point(const Positions& x, const std::vector<Triangle>& tris) {
  return tris.empty() ? Vec3::Zero() : x[tris.front()[0]];
}

}  // namespace

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

TriangleAreaGradient triangle_area_gradient(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriangleAreaGradient g;
  const Vec3 n = (b - a).cross(c - a);
  const double norm = n.norm();
  g.area = 0.5 * norm;
  if (!(norm > 0)) return g;
  const Vec3 nh = n / norm;
  g.grad = {0.5 * nh.cross(c - b), 0.5 * nh.cross(a - c), 0.5 * nh.cross(b - a)};
  return g;
}

double surface_area(const Positions& x, const std::vector<Triangle>& tris) {
  double sum = 0;
  for (const Triangle& t : tris) sum += triangle_area(x[t[0]], x[t[1]], x[t[2]]);
  return sum;
}

double enclosed_volume(const Positions& x, const std::vector<Triangle>& tris) {
  // Sum of signed tetrahedra x1 . (x2 x x3) / 6 (positive for an outward surface).
  const Vec3 o = reference_point(x, tris);
  double six_v = 0;
  for (const Triangle& t : tris) six_v += (x[t[0]] - o).dot((x[t[1]] - o).cross(x[t[2]] - o));
  return six_v / 6.0;
}

Vec3 volume_centroid(const Positions& x, const std::vector<Triangle>& tris) {
  // Divergence theorem on the signed tetrahedra (o, x1, x2, x3): each contributes its volume at its
  // centroid (o + x1 + x2 + x3)/4; exact for any closed oriented surface.
  const Vec3 o = reference_point(x, tris);
  double six_v = 0;
  Vec3 moment = Vec3::Zero();
  for (const Triangle& t : tris) {
    const Vec3 a = x[t[0]] - o, b = x[t[1]] - o, c = x[t[2]] - o;
    const double v6 = a.dot(b.cross(c));
    six_v += v6;
    moment += v6 * (a + b + c);
  }
  if (six_v == 0) return o;
  return o + moment / (4.0 * six_v);
}

void element_areas(const Positions& x, const std::vector<Triangle>& tris, std::vector<double>& out) {
  out.resize(tris.size());
  for (std::size_t e = 0; e < tris.size(); ++e) out[e] = triangle_area(x[tris[e][0]], x[tris[e][1]], x[tris[e][2]]);
}

}  // namespace ghostflow::sim
