#pragma once
// The fixed connectivity of a triangle mesh that force terms and diagnostics walk: each node's
// corners (for gathers that let loops over nodes run in parallel without atomics) and each
// triangle's neighbour across each edge (pseudo-normals, dihedral angles, the check that a
// membrane is closed and consistently oriented). Built once per mesh; the positions do not enter.
#include "sim/types.hpp"

#include <cstddef>
#include <vector>

namespace ghostflow::sim {

// Node n's corners are slot[start[n] .. start[n + 1]), each 3 t + k: corner k of triangle t.
struct CornerSlots {
  std::vector<int> start, slot;
  int begin(std::size_t n) const { return start[n]; }
  int end(std::size_t n) const { return start[n + 1]; }
};

// `tris` index nodes first_node .. first_node + nodes - 1 (a capsule's part of the run's array);
// the slots are indexed by n - first_node.
CornerSlots corner_slots(const std::vector<Triangle>& tris, std::size_t nodes, std::size_t first_node = 0);

struct EdgeNeighbours {
  // across[3 t + k]: the triangle on the other side of edge (v_k, v_k+1) of triangle t, -1 where
  // no triangle has it.
  std::vector<int> across;
  bool closed = true;      // every edge has a triangle on each side
  bool oriented = true;    // no directed edge appears twice (neighbours traverse a shared edge oppositely)
};

EdgeNeighbours edge_neighbours(const std::vector<Triangle>& tris);

}  // namespace ghostflow::sim
