#pragma once
// Global measures of a closed oriented membrane: surface area, enclosed volume, centroid,
// element areas. Positions are never wrapped into the periodic box (a membrane that straddles
// the boundary stays one connected surface), so these formulas need no periodic handling.
#include "types.hpp"

namespace ghostflow::sim {

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c);
double surface_area(const Positions& x, const std::vector<Triangle>& tris);
double enclosed_volume(const Positions& x, const std::vector<Triangle>& tris);
// Centroid of the enclosed volume (divergence theorem); exact for a closed oriented surface.
Vec3 volume_centroid(const Positions& x, const std::vector<Triangle>& tris);
void element_areas(const Positions& x, const std::vector<Triangle>& tris, std::vector<double>& out);

}  // namespace ghostflow::sim
