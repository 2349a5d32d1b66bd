#pragma once
// The capsules' meshes at the start of a run: each capsule's mesh in its initial place in the box,
// its stress-free rest shape, and all of them as the run's one global node array.
#include "sim/membrane/mesh.hpp"
#include "sim/scene.hpp"

#include <vector>

namespace ghostflow::sim {

// The mesh of each capsule in its initial place in the box (at its center relative to the box
// centre moved onto the zero-velocity plane of the driver), each in its own node numbering.
std::vector<TriMesh> build_capsule_meshes(const Scene& scene);
// The stress-free shape of each capsule, the force terms' reference: its initial mesh shrunk by
// 1/(1 + inflation) about its centroid, or the initial mesh itself for an uninflated membrane.
std::vector<TriMesh> rest_shapes(const Scene& scene, const std::vector<TriMesh>& initial);
// The meshes as one: nodes of capsule 0, then capsule 1, ...; triangles renumbered to match. The
// run's global node array. Exposed for tests and the dry run.
TriMesh concatenate(const std::vector<TriMesh>& meshes);
TriMesh build_initial_mesh(const Scene& scene);

}  // namespace ghostflow::sim
