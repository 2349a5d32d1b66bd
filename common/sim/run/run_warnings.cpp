#include "sim/run/run_warnings.hpp"

#include "sim/time/inertia_limits.hpp"
#include "sim/diagnostics/mesh_health.hpp"
#include "sim/run/message_number.hpp"

#include <cmath>
#include <string>

namespace ghostflow::sim {

// Two capsules closer than h at some time of the run: their interaction there is the grid's.
void assess_contact(RunSummary& r, const ClosestApproach& closest, double h) {
  if (!(closest.gap < h)) return;
  const std::string who = closest.capsule_a == closest.capsule_b
                              ? "capsule " + std::to_string(closest.capsule_a) + " and its own periodic image"
                              : "capsules " + std::to_string(closest.capsule_a) + " and " + std::to_string(closest.capsule_b);
  r.warnings.push_back(
      {"capsules_in_contact",
       who + " came within " +
           message_number(closest.gap) + " a of each other (gamma_dot t = " + message_number(closest.t) +
           "), closer than the grid spacing h = " + message_number(h) +
           " a: there the kernel's support spans both membranes, so the film between them is not resolved and the "
           "pair's interaction near its closest approach depends on h; " +
           (closest.capsule_a == closest.capsule_b ? "enlarge the box (domain.box), or refine the grid for a gap of several h"
                                                   : "refine the grid for a gap of several h")});
}

// Area locking: with K far above the viscous stress, each flat triangle's area is all but fixed,
// and the immersed boundary's smooth node velocities cannot keep every triangle's area while the
// membrane turns. Measured on a sphere (Evans-Skalak, G = 0.03, 32^3, semi_implicit dt 1e-3, to
// gamma_dot t = 0.5; its membrane turns at about 32 degrees per unit of gamma_dot t when soft),
// per element: K/(eta gamma_dot a) = 3.3e4 turns at 28.8, 3.3e5 at 14.1 (n = 18) and 11.8
// (n = 36), 2.8e6 at 5.3 (n = 18) and 1.3 (n = 36: a finer mesh locks more; 5.3 on 64^3). The explicit
// and implicit steps lock alike (it is the discretisation, not the time step). On node patches
// (nodal_area.hpp) the same runs turn at 31.8 (3.3e4), 30.3 and 25.1 (3.3e5, n = 18 and 36), 24.9
// and 21.1 (2.8e6): about three quarters of the free rate at the red cell's modulus, where the
// per-element term is stuck.
constexpr double max_unlocked_area_stiffness_element = 1e5, max_unlocked_area_stiffness_node = 1e6;

namespace {

void warn_of_area_locking(std::vector<RunWarning>& warnings, const Scene& sc) {
  for (std::size_t c = 0; c < sc.capsules.size(); ++c) {
    const MembraneSpec& m = sc.capsules[c].membrane;
    const double stiffness = area_modulus_in_law_units(m) / m.G;  // K / (eta gamma_dot a)
    const bool nodal = m.area_discretisation == AreaDiscretisation::node;
    const double limit = nodal ? max_unlocked_area_stiffness_node : max_unlocked_area_stiffness_element;
    if (!(stiffness > limit)) continue;
    const std::string who = sc.capsules.size() > 1 ? "capsule " + std::to_string(c) + ": " : "";
    const std::string head = who + "the area modulus is K = " + message_number(stiffness) + " eta gamma_dot a, above " + message_number(limit);
    if (nodal) {
      warnings.push_back(
          {"membrane_area_locking",
           head + ": even on node patches the areas slow the membrane's tangential motion (a sphere's membrane turns "
                  "at about three quarters of its free rate at K = 2.8e6 on 32^3), so read its motion and "
                  "inclination as partly locked; a finer grid locks less"});
    } else {
      warnings.push_back(
          {"membrane_area_locking",
           head + ": the triangles' areas then lock the membrane's tangential motion (a sphere's membrane that "
                  "should turn at gamma_dot/2 turns at half that rate at K = 3.3e5 and at a fifth or less at 2.8e6 on "
                  "32^3), so its motion and inclination are those of a stuck membrane, not of an inextensible one; a "
                  "finer mesh locks more, a finer grid less. " +
                  std::string(m.law == LawType::evans_skalak
                                  ? "Evaluate the area term on node patches (capsule.membrane.area_discretisation: "
                                    "\"node\"), which turns at three quarters of the free rate or more up to K = 2.8e6 "
                                    "on 32^3 and nearly at it on 64^3, or hold"
                                  : "Hold") +
                  " the total area with capsule.membrane.global_area_modulus and a local area modulus K <= 1e5 eta "
                  "gamma_dot a"});
    }
  }
}

}  // namespace

// Resolution and wrinkling of each capsule at the end (or at the last good state of a failed run).
// Resolution: Peskin's rule wants node spacings below h/2, which the paper's own 7,778-node mesh
// does not meet on 64^3 at rest; what a user must hear about is a membrane that stretched past it
// during the run (its longest edge half as long again as at the start), or past h itself.
void assess_membranes(RunSummary& r, const Scene& sc, const MembraneForces& membranes,
                      const std::vector<TriMesh>& reference, const Positions& x) {
  const double h = sc.domain.box / sc.domain.grid;
  for (std::size_t c = 0; c < membranes.capsule_count(); ++c) {
    const MeshHealth m = mesh_health(x, membranes.capsule(c).triangles());
    const double edge0 = mesh_quality(reference[c]).edge_max;
    const std::string who = membranes.capsule_count() > 1 ? "capsule " + std::to_string(c) + ": " : "";
    if (m.edge_max > h || (m.edge_max > 0.5 * h && m.edge_max > 1.5 * edge0))
      r.warnings.push_back(
          {"under_resolved_membrane",
           who + "element edges grew from " + message_number(edge0) + " to " + message_number(m.edge_max) + " a, against a grid spacing h = " +
               message_number(h) + ": past h/2 the kernel leaks between nodes and the grid no longer sees the membrane's "
               "strain there; refine the mesh (capsule.mesh.n) and the grid, or lower G"});
    if (m.dihedral_max_deg > wrinkle_deg)
      r.warnings.push_back(
          {"membrane_wrinkling",
           who + "neighbouring elements meet at up to " + message_number(m.dihedral_max_deg) + " degrees (" +
               message_number(100 * m.wrinkled_fraction) + " % of edges above " + message_number(wrinkle_deg) +
               "): the membrane wrinkles or folds at the mesh scale, which a membrane without bending stiffness does "
               "under compression; add capsule.membrane.bending, or read the result as mesh-dependent"});
  }
}

namespace {

// The spec layer refuses time steps the explicit advection cannot take; this says whether the grid
// resolves the flow at all.
void warn_of_unresolved_inertia(std::vector<RunWarning>& warnings, const Scene& sc) {
  if (!(sc.flow.reynolds > 0)) return;
  const InertiaLimits in = inertia_limits(sc);
  if (in.cell_reynolds > max_resolved_cell_reynolds)
    warnings.push_back(
        {"unresolved_inertia",
         "the cell Reynolds number reynolds * U * h = " + message_number(in.cell_reynolds) + " (U = " + message_number(in.speed) +
             ", the shear's largest speed) is above " + message_number(max_resolved_cell_reynolds) +
             ": the grid does not resolve the flow's shear layers and the explicit advection oscillates between "
             "cells; refine the grid to N >= " +
             std::to_string(int(std::ceil(sc.flow.reynolds * in.speed * sc.domain.box / max_resolved_cell_reynolds))) +
             " or lower reynolds"});
}

}  // namespace

std::vector<RunWarning> scene_warnings(const Scene& sc) {
  std::vector<RunWarning> warnings;
  warn_of_unresolved_inertia(warnings, sc);
  warn_of_area_locking(warnings, sc);
  return warnings;
}

}  // namespace ghostflow::sim
