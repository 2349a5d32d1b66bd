// Mesh health (common/sim/diagnostics/mesh_health.*): the longest edge, and dihedral angles that tell a smooth
// membrane from one wrinkled or folded at the mesh scale.
#include "sim/diagnostics/mesh_health.hpp"

#include "sim/membrane/mesh.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::sim;

TEST_CASE("a smooth sphere has small dihedral angles, a node pushed through its neighbours is a fold", "[mesh_health]") {
  const TriMesh m = make_cubed_sphere(12, 1.0);
  const MeshHealth smooth = mesh_health(m.nodes, m.tris);
  INFO("max dihedral " << smooth.dihedral_max_deg << " deg, longest edge " << smooth.edge_max);
  CHECK(smooth.dihedral_max_deg < 15);
  CHECK(smooth.wrinkled_fraction == 0);
  CHECK(smooth.edge_max == Approx(mesh_quality(m).edge_max));

  Positions x = m.nodes;
  x[100] *= 0.8;  // a dent deeper than the mesh spacing
  const MeshHealth dented = mesh_health(x, m.tris);
  INFO("dented: max dihedral " << dented.dihedral_max_deg << " deg, " << dented.wrinkled_fraction << " of edges");
  CHECK(dented.dihedral_max_deg > wrinkle_deg);
  CHECK(dented.wrinkled_fraction > 0);
  CHECK(dented.wrinkled_fraction < 0.01);
}
