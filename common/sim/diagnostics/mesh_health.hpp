#pragma once
// Whether a deformed membrane is still what the discretisation can represent, read off its
// triangles at the end of a run:
//  - resolution: the immersed-boundary coupling needs node spacings below about the grid spacing
//    h; a membrane stretched until its edges are longer than h lets fluid through between nodes
//    (the kernel leaks) and its forces no longer reach every grid cell they should;
//  - wrinkling: a compressed membrane without bending stiffness buckles at the mesh scale, which
//    shows as large angles between the normals of neighbouring triangles (a smooth membrane of
//    curvature radius R has dihedral angles of about ds/R, a few degrees here).
#include "sim/types.hpp"

#include <vector>

namespace ghostflow::sim {

struct MeshHealth {
  double edge_max = 0;           // longest edge, units of a
  double dihedral_max_deg = 0;   // largest angle between the normals of two triangles sharing an edge
  double wrinkled_fraction = 0;  // fraction of edges with a dihedral angle above wrinkle_deg
};

// A dihedral angle above this is a fold or a wrinkle, not curvature the mesh resolves.
inline constexpr double wrinkle_deg = 30.0;

MeshHealth mesh_health(const Positions& x, const std::vector<Triangle>& tris);

}  // namespace ghostflow::sim
