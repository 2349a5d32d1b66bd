#pragma once
// How a run that cannot go on says so: each diagnosed failure sets the summary's status, its error
// code and a message with the step, the time and what to change (the largest stable dt, a finer
// grid, ...). simulation.cpp calls them and keeps the last good state.
#include "sim/diagnostics/capsule_contact.hpp"
#include "sim/coupling/coupled_system.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/scene.hpp"
#include "sim/run/simulation.hpp"
#include "sim/diagnostics/stability_watch.hpp"
#include "sim/time/time_integrator.hpp"

namespace ghostflow::sim {

// The stability watch's alarm (numerical_instability), with the linearised explicit step's limit
// estimated about the initial shape `mesh` through the run's own system.
void fail_unstable(RunSummary& r, const Scene& sc, CoupledSystem& sys, const TriMesh& mesh, long step, double t,
                   const Alarm& alarm);
// A linearly implicit step whose Krylov solve did not reach its tolerance (implicit_solve_failed).
void fail_solve(RunSummary& r, const Scene& sc, long step, double t, const LinearSolveReport& solve);
// A capsule's node inside another capsule or its own periodic image (capsules_interpenetrated).
void fail_interpenetration(RunSummary& r, const Scene& sc, double h, long step, double t, const ContactMeasure& m);

}  // namespace ghostflow::sim
