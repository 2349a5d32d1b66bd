// The mesh's connectivity: every node's corners and nothing else, each triangle's neighbours
// across its edges (mutual, and sharing that edge), and the two ways a membrane can be broken
// (a hole, a flipped triangle) told apart.
#include "sim/membrane/mesh.hpp"
#include "sim/membrane/mesh_topology.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace ghostflow::sim;

TEST_CASE("each node's corner slots are exactly the corners at that node", "[mesh]") {
  const TriMesh m = make_cubed_sphere(6, 1.0);
  const CornerSlots c = corner_slots(m.tris, m.nodes.size());
  REQUIRE(c.start.size() == m.nodes.size() + 1);
  CHECK(c.slot.size() == 3 * m.tris.size());
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    CHECK(c.end(n) - c.begin(n) >= 3);  // a closed surface: at least three triangles meet at a node
    for (int k = c.begin(n); k < c.end(n); ++k) {
      const int slot = c.slot[std::size_t(k)];
      CHECK(m.tris[std::size_t(slot / 3)][slot % 3] == int(n));
    }
  }
  // The same mesh as a second capsule of a run (its nodes numbered after another's): the same slots.
  const std::size_t first = 1000;
  std::vector<Triangle> shifted = m.tris;
  for (auto& t : shifted)
    for (int& v : t) v += int(first);
  const CornerSlots d = corner_slots(shifted, m.nodes.size(), first);
  CHECK(d.start == c.start);
  CHECK(d.slot == c.slot);
}

TEST_CASE("each triangle's neighbour across an edge shares that edge and sees it back", "[mesh]") {
  const TriMesh m = make_cubed_sphere(6, 1.0);
  const EdgeNeighbours e = edge_neighbours(m.tris);
  CHECK(e.closed);
  CHECK(e.oriented);
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int u = e.across[3 * t + std::size_t(k)];
      REQUIRE(u >= 0);
      CHECK(u != int(t));
      const int a = m.tris[t][k], b = m.tris[t][(k + 1) % 3];
      const Triangle& other = m.tris[std::size_t(u)];
      int back = -1;  // the neighbour's edge (b, a)
      for (int j = 0; j < 3; ++j)
        if (other[j] == b && other[(j + 1) % 3] == a) back = j;
      REQUIRE(back >= 0);
      CHECK(e.across[3 * std::size_t(u) + std::size_t(back)] == int(t));
    }
}

TEST_CASE("a hole and a flipped triangle are told apart", "[mesh]") {
  TriMesh m = make_cubed_sphere(4, 1.0);
  SECTION("a triangle removed: open, still oriented, its three neighbours see nothing there") {
    m.tris.pop_back();
    const EdgeNeighbours e = edge_neighbours(m.tris);
    CHECK_FALSE(e.closed);
    CHECK(e.oriented);
    CHECK(std::count(e.across.begin(), e.across.end(), -1) == 3);
  }
  SECTION("a triangle flipped: not oriented") {
    std::swap(m.tris[0][1], m.tris[0][2]);
    const EdgeNeighbours e = edge_neighbours(m.tris);
    CHECK_FALSE(e.oriented);
  }
}
