#pragma once
// Global measures of a closed oriented membrane: surface area, enclosed volume, centroid,
// element areas. Positions are never wrapped into the periodic box (a membrane that straddles
// the boundary stays one connected surface), so these formulas need no periodic handling.
#include "sim/types.hpp"

#include <array>

namespace ghostflow::sim {

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c);
// A triangle's area and its gradient with respect to each corner, dA/dx_a = (1/2) n^ x (x_c - x_b)
// for the corners (a, b, c) in order (n^ its unit normal); zero gradients for a degenerate one.
struct TriangleAreaGradient {
  double area = 0;
  std::array<Vec3, 3> grad{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};
TriangleAreaGradient triangle_area_gradient(const Vec3& a, const Vec3& b, const Vec3& c);
double surface_area(const Positions& x, const std::vector<Triangle>& tris);
double enclosed_volume(const Positions& x, const std::vector<Triangle>& tris);
// Centroid of the enclosed volume (divergence theorem); exact for a closed oriented surface.
Vec3 volume_centroid(const Positions& x, const std::vector<Triangle>& tris);
void element_areas(const Positions& x, const std::vector<Triangle>& tris, std::vector<double>& out);

}  // namespace ghostflow::sim
