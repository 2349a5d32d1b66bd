#pragma once
// What a run that went through must still say about its result (the summary's warnings): capsules
// closer than the grid resolves, membranes whose area modulus locks them, elements grown past the
// grid spacing or folded at the mesh scale, inertia the grid does not resolve.
#include "sim/diagnostics/capsule_contact.hpp"
#include "sim/membrane/membrane_forces.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/scene.hpp"
#include "sim/run/simulation.hpp"

#include <vector>

namespace ghostflow::sim {

// capsules_in_contact: the closest approach of the run, when below h.
void assess_contact(RunSummary& r, const ClosestApproach& closest, double h);
// What the scene alone says before anything runs (the dry run shows them, the run's result
// carries them): membrane_area_locking, an area modulus far above the viscous stress, and
// unresolved_inertia, a Navier-Stokes scene whose cell Reynolds number is past what the grid
// resolves.
std::vector<RunWarning> scene_warnings(const Scene& sc);
// under_resolved_membrane and membrane_wrinkling, from each capsule's elements at x.
void assess_membranes(RunSummary& r, const Scene& sc, const MembraneForces& membranes,
                      const std::vector<TriMesh>& reference, const Positions& x);

}  // namespace ghostflow::sim
