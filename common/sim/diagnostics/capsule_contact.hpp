#pragma once
// How close the membranes of different capsules come, and whether one has passed into another
// (a capsule's own periodic images count as other capsules: one stretched to the box's size meets
// itself through the boundary).
// Nothing in the immersed boundary method keeps two membranes apart: they feel each other only
// through the fluid, and once their gap is below about the grid spacing h the kernel's support
// spans both, so the grid cannot resolve the film between them, the two membranes move with
// nearly the same velocity, and a strong enough push carries one through the other. The run then
// goes on without a non-finite value or a bad element and ends with garbage, so it is watched for
// here:
//  - the gap: the smallest distance from a node of one capsule to another's membrane (periodic
//    images included), with its pair and time, for the `capsules_in_contact` warning;
//  - interpenetration: a node of one capsule inside another's triangulated membrane, by more than
//    a tenth of h. The node's nearest point on the other's triangles near it gives the distance,
//    and the sign is that of the angle-weighted pseudo-normal of the feature (face, edge or
//    vertex) the nearest point lies on (Baerentzen & Aanaes, IEEE TVCG 11, 2005): exact for a
//    closed, consistently oriented mesh, where a nodal normal at the nearest node misreads points
//    near a coarse or stretched element's far corner as inside by up to an edge times its tilt. A
//    node cannot cross deeper than h unseen between two measures (ContactSchedule).
// A measure costs a bounding-sphere test per pair; only pairs within h of touching are searched
// node by node (the other's triangles near the pair's overlap, binned in cells of side h). The
// gap is then the distance from a node to the other's surface, where it is below h.
#include "sim/membrane/mesh_topology.hpp"
#include "sim/state_archive.hpp"
#include "sim/types.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace ghostflow::sim {

// One capsule's part of the run's global node array, and its triangles (global numbering,
// closed and outward oriented).
struct CapsuleNodes {
  std::size_t first = 0, count = 0;
  const std::vector<Triangle>* tris = nullptr;
};

// The fixed topology a signed distance to a capsule's surface needs: each node's corners (for
// the vertices' pseudo-normals) and each triangle's neighbour across each edge (for the edges').
struct SurfaceTopology {
  CornerSlots corners;       // each node's corners (local numbering)
  std::vector<int> across;   // 3 t + k: the triangle across edge (v_k, v_k+1)
};

struct ContactMeasure {
  // The smallest distance from a node of one capsule to the membrane of another, units of a;
  // infinite when no pair's bounding spheres come within h of each other.
  double gap = std::numeric_limits<double>::infinity();
  int capsule_a = -1, capsule_b = -1;  // the pair at that gap (the same twice: a capsule and its image)
  // The deepest node of one capsule inside another (units of a), 0 when none is inside by more
  // than the tolerance; the node (its index within its capsule), its capsule and the one it is inside.
  double penetration = 0;
  long inside_node = -1;
  int inside_capsule = -1, host_capsule = -1;
  bool interpenetrated() const { return inside_node >= 0; }
};

// The closest approach over a run: the smallest gap measured and when, for the end-of-run warning
// (kept in checkpoints, so a resumed run warns as an uninterrupted one would).
struct ClosestApproach {
  double gap = std::numeric_limits<double>::infinity();
  double t = 0;
  int capsule_a = -1, capsule_b = -1;
  void update(const ContactMeasure& m, double time);
  void save(StateWriter& w) const;
  void load(StateReader& r);
};

// When to measure again: no node of one capsule can reach another's membrane before the nodes
// together have moved by the gap, so after a measure the run skips the search while twice the
// largest node displacement of each step, summed, stays below half the gap found (at most h/2;
// no gap: h/2). Far apart or touching, every step's bounding spheres are still compared; in
// sustained contact at a gap of 0.1 a this measures every fourth step or so instead of each.
// Kept in checkpoints, so a resumed run measures at the same steps as an uninterrupted one.
struct ContactSchedule {
  double travel = 0;  // since the last measure: the sum over steps of twice the largest displacement
  double slack = 0;   // the travel allowed before the next
  // Adds a step's largest node displacement; true when a measure is due.
  bool due(double largest_displacement) {
    travel += 2 * largest_displacement;
    return travel >= slack;
  }
  void measured(double gap, double h) {
    travel = 0;
    slack = 0.5 * std::min(gap, h);
  }
  void save(StateWriter& w) const;
  void load(StateReader& r);
};

class CapsuleContact {
 public:
  // `box`: the periodic box's side; `h` its grid spacing (the search radius, and a tenth of it the
  // depth that counts as inside).
  CapsuleContact(std::vector<CapsuleNodes> capsules, double box, double h);

  ContactMeasure measure(const Positions& x) const;

 private:
  std::vector<CapsuleNodes> capsules_;
  std::vector<SurfaceTopology> topology_;
  double box_, h_;
};

}  // namespace ghostflow::sim
