#include "sim/membrane/mesh_topology.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace ghostflow::sim {

CornerSlots corner_slots(const std::vector<Triangle>& tris, std::size_t nodes, std::size_t first_node) {
  CornerSlots c;
  c.start.assign(nodes + 1, 0);
  for (const Triangle& t : tris)
    for (const int v : t) ++c.start[std::size_t(v) - first_node + 1];
  for (std::size_t n = 0; n < nodes; ++n) c.start[n + 1] += c.start[n];
  c.slot.resize(std::size_t(c.start[nodes]));
  std::vector<int> fill(c.start.begin(), c.start.end() - 1);
  // In triangle order within each node, as the per-node lists the terms used to build.
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) c.slot[std::size_t(fill[std::size_t(tris[t][k]) - first_node]++)] = int(3 * t) + k;
  return c;
}

EdgeNeighbours edge_neighbours(const std::vector<Triangle>& tris) {
  // Every directed edge (from, to) with its slot 3 t + k, sorted: a shared edge's two directions
  // are then found by a binary search instead of a tree of pairs.
  struct Directed {
    std::int64_t key;
    int slot;
    bool operator<(const Directed& o) const { return key < o.key || (key == o.key && slot < o.slot); }
  };
  const auto key = [](int from, int to) { return (std::int64_t(from) << 32) | std::uint32_t(to); };
  std::vector<Directed> edges;
  edges.reserve(3 * tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) edges.push_back({key(tris[t][k], tris[t][(k + 1) % 3]), int(3 * t) + k});
  std::sort(edges.begin(), edges.end());
  EdgeNeighbours e;
  e.across.assign(3 * tris.size(), -1);
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].key == edges[i - 1].key) e.oriented = false;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto reverse = key(tris[t][(k + 1) % 3], tris[t][k]);
      const auto it = std::lower_bound(edges.begin(), edges.end(), Directed{reverse, -1});
      if (it != edges.end() && it->key == reverse)
        e.across[3 * t + std::size_t(k)] = it->slot / 3;
      else
        e.closed = false;
    }
  return e;
}

}  // namespace ghostflow::sim
