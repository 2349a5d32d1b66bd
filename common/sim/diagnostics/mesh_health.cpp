#include "sim/diagnostics/mesh_health.hpp"

#include "sim/membrane/mesh_topology.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ghostflow::sim {

MeshHealth mesh_health(const Positions& x, const std::vector<Triangle>& tris) {
  MeshHealth h;
  std::vector<Vec3> normal(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Triangle& tri = tris[t];
    normal[t] = (x[tri[1]] - x[tri[0]]).cross(x[tri[2]] - x[tri[0]]).normalized();
  }
  // Each edge once: from the triangle of the lower index of the two that share it.
  const std::vector<int> across = edge_neighbours(tris).across;
  std::size_t edges = 0, wrinkled = 0;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int v = 0; v < 3; ++v) {
      const int a = tris[t][v], b = tris[t][(v + 1) % 3];
      h.edge_max = std::max(h.edge_max, (x[a] - x[b]).norm());
      const int other = across[3 * t + std::size_t(v)];
      if (other <= int(t)) continue;  // seen from the other side, or an open edge
      const double c = std::clamp(normal[t].dot(normal[std::size_t(other)]), -1.0, 1.0);
      const double deg = std::acos(c) * 180.0 / std::numbers::pi;
      h.dihedral_max_deg = std::max(h.dihedral_max_deg, deg);
      ++edges;
      if (deg > wrinkle_deg) ++wrinkled;
    }
  h.wrinkled_fraction = edges ? double(wrinkled) / double(edges) : 0.0;
  return h;
}

}  // namespace ghostflow::sim
