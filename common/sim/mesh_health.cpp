#include "mesh_health.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace ghostflow::sim {

MeshHealth mesh_health(const Positions& x, const std::vector<Triangle>& tris) {
  MeshHealth h;
  std::vector<Vec3> normal(tris.size());
  // Each undirected edge and the first triangle seen on it; the second closes it.
  std::map<std::pair<int, int>, int> open;
  std::size_t edges = 0, wrinkled = 0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Triangle& tri = tris[t];
    normal[t] = (x[tri[1]] - x[tri[0]]).cross(x[tri[2]] - x[tri[0]]).normalized();
    for (int v = 0; v < 3; ++v) {
      const int a = tri[v], b = tri[(v + 1) % 3];
      h.edge_max = std::max(h.edge_max, (x[a] - x[b]).norm());
      const auto key = std::minmax(a, b);
      const auto it = open.find(key);
      if (it == open.end()) {
        open.emplace(key, int(t));
        continue;
      }
      const double c = std::clamp(normal[t].dot(normal[it->second]), -1.0, 1.0);
      const double deg = std::acos(c) * 180.0 / std::numbers::pi;
      h.dihedral_max_deg = std::max(h.dihedral_max_deg, deg);
      ++edges;
      if (deg > wrinkle_deg) ++wrinkled;
      open.erase(it);
    }
  }
  h.wrinkled_fraction = edges ? double(wrinkled) / double(edges) : 0.0;
  return h;
}

}  // namespace ghostflow::sim
