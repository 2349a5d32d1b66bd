#pragma once
// Closed triangulated membrane surfaces: generators for the paper's shapes and mesh quality.
// Every generator returns a mesh oriented outward (counter-clockwise seen from outside), so that
// volume and cross sections have the right sign; forces do not depend on the orientation.
#include "sim/types.hpp"

namespace ghostflow::sim {

struct TriMesh {
  Positions nodes;
  std::vector<Triangle> tris;
};

// Cubed sphere of radius `radius` centred at the origin: 6 n^2 + 2 nodes, 12 n^2 triangles
// (n = 36 gives the paper's 7,778 nodes / 15,552 triangles). Equiangular face mapping.
TriMesh make_cubed_sphere(int n, double radius);

// Oblate spheroid with semi-axes (r_long, r_short, r_long) before tilting: the symmetry (short)
// axis lies along y, in the plane of shear (x-y), then the shape is rotated by tilt_deg about z,
// so the shear-plane section is an ellipse of axis ratio `aspect` whose long axis makes tilt_deg
// with the flow direction x. aspect = short/long in (0, 1].
TriMesh make_spheroid(int n, double r_long, double aspect, double tilt_deg);

// Equivalent-sphere radius of a spheroid with long semi-axis 1 (used to scale to a reference a).
double spheroid_equal_volume_radius(double aspect);
double spheroid_equal_area_radius(double aspect);

// Evans & Fung biconcave discoid (eqs 38-39, C2 = -1.122762, docs/method.md#physics-notes), rim radius
// `r_rim`, symmetry axis along y rotated by tilt_deg about z (tilt 0: disc edge-on along x).
TriMesh make_biconcave(int n, double r_rim, double tilt_deg);
// Surface area of the discoid with rim radius 1 (numerically, on a fine mesh), to scale to an area.
double biconcave_unit_rim_area();

// Reverses triangles so that the signed volume is positive (outward orientation).
void orient_outward(TriMesh& mesh);

struct MeshQuality {
  double area_min = 0;      // smallest element area
  double area_max = 0;      // largest element area
  double area_ratio = 0;    // min/max (1 = perfectly uniform)
  double edge_min = 0;      // shortest edge length
  double edge_max = 0;      // longest edge length
};
MeshQuality mesh_quality(const TriMesh& mesh);

// Translate every node by `shift`.
void translate(TriMesh& mesh, const Vec3& shift);

}  // namespace ghostflow::sim
