#pragma once
// The membrane's cross section in the plane of shear z = z_plane (eq 12 diagnostics).
// Triangles are cut with a half-open rule (a node with z >= z_plane counts as above), so a ring of
// nodes lying exactly on the plane neither loses nor doubles segments. Each segment is oriented by
// e_z x n (n the outward triangle normal), so Green's theorem over the segments gives the area and
// the moments of the section without chaining a polygon.
#include "sim/types.hpp"

namespace ghostflow::sim {

struct SectionSegment {
  Eigen::Vector2d a, b;  // oriented: interior on the left
  int tri = -1;          // triangle it comes from
};

std::vector<SectionSegment> cut_section(const Positions& x, const std::vector<Triangle>& tris,
                                        double z_plane);

struct SectionShape {
  double area = 0;
  Eigen::Vector2d centroid{0, 0};
  double taylor_D = 0;         // (L-B)/(L+B) of the ellipse with the section's second moments
  double inclination_deg = 0;  // angle of the long axis to the flow direction x, in (-90, 90]
  double length = 0;           // L, 2 x semi-major axis of that ellipse
  double breadth = 0;          // B, 2 x semi-minor axis
};

// Inertia-ellipse Taylor parameter and inclination of the section (smoother than the
// extreme-diameter rule; docs/method.md#physics-notes).
SectionShape section_shape(const std::vector<SectionSegment>& segments);

// Closed polygon(s) of the section, chained through shared mesh edges, for profile output.
// Returns each loop as a list of points in order.
std::vector<std::vector<Eigen::Vector2d>> section_loops(const Positions& x,
                                                        const std::vector<Triangle>& tris,
                                                        double z_plane);

}  // namespace ghostflow::sim
