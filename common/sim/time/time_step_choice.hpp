#pragma once
// The time step of a run, and why it is that one. A job gives dt, or asks for `"dt": "auto"`:
// then the engine takes the smallest of
//  - stability (explicit euler, rk2): 0.8 of the largest stable dt of the linearised step, found
//    by power iteration on the run's own chain (stable_dt_estimate.hpp);
//  - accuracy (every integrator): a fraction of the fastest physical time scale the membrane
//    must follow, tau = min(Ca, eta a^3 / kappa) in units of 1/gamma_dot (the membrane's shear
//    relaxation time eta a / G_s and, with bending, its bending one): 0.25 tau for the
//    first-order steps (euler, semi_implicit), tau for the second-order ones (rk2, ros2), and
//    never more than a cap on gamma_dot dt by integrator, so that the deformation the shear
//    drives is followed: euler 0.005, semi_implicit 0.001, rk2 0.04, ros2 0.01;
//  - the linear solver (semi_implicit, ros2): 1000 times the explicit limit. The implicit steps
//    have no stability bound, but unpreconditioned GMRES needs more iterations the further dt is
//    past that limit (measured: ~25 at 30x, ~95 at 630x), and past ~1000x it outgrows its restart
//    length and stalls;
//  - inertia (reynolds > 0): 0.8 of the explicit advection's limit (inertia_limits.hpp);
// and then shortens it to outputs.every / k (k whole) so that samples fall on steps.
// The accuracy constants come from our own convergence runs, not from any published number. The
// fractions of tau: the 2:1 oblate ghost at G = 0.03, beta = 100 (the first-order step's D(2)
// error is about 1.8 % x dt/tau, the second-order one's about 0.02 % x (dt/tau)^2). The caps: the
// stiff Evans-Skalak sphere (D(0) = 0, so D is all deformation; n = 18, 32^3, to gamma_dot t =
// 0.5), whose D error is flat in gamma_dot dt rather than in dt/tau. semi_implicit's is first
// order with |dD| up to 0.45 gamma_dot dt (beta 1e3, G 0.03: -4.8 % of D at dt 0.005, -0.62 % at
// 6.25e-4; 0.25 gamma_dot dt at beta 100, 0.15 at 1e4, 0.34 at G 0.3), so its cap 0.001 keeps
// |dD| below about 5e-4; ros2's is second order, |dD| up to 4.6 (gamma_dot dt)^2, 5e-4 at its cap
// 0.01. Explicit Euler at 0.005 is within 0.3 % of rk2 wherever both run (0.17 gamma_dot dt at
// most), and rk2 is limited by stability long before its cap matters on these membranes.
#include "sim/scene.hpp"
#include "sim/types.hpp"

#include <string>

namespace ghostflow::sim {

class CoupledSystem;  // coupled_system.hpp (which reaches this header through simulation.hpp)

struct TimeStepChoice {
  double dt = 0;
  bool automatic = false;     // "auto": chosen by the engine; otherwise the job's own
  double explicit_limit = 0;  // largest stable explicit dt (0: not estimated)
  std::string explicit_limit_source;  // "power_iteration" (the run) or "rule_of_thumb" (before it)
  double accuracy_limit = 0;
  double solver_limit = 0;    // linearly implicit steps only
  double inertia_limit = 0;   // reynolds > 0 only
  std::string limited_by;     // "job", "stability", "accuracy", "solver", "inertia" or "duration"
};

// tau: the fastest physical time scale of the job's membranes, in units of 1/gamma_dot.
double membrane_time_scale(const Scene& sc);
// The accuracy part of the rule, for the job's integrator.
double accuracy_time_step(const Scene& sc);
// Before the run, without a solver: the explicit limit from the measured scaling laws,
// 41 eta h / (K + G_s) for the elastic term and 11 eta h^3 / kappa for bending (5-15 % above
// the power iteration on the cases in docs/results.md#dt-auto).
double rule_of_thumb_explicit_limit(const Scene& sc);
// The rule above for a given explicit limit (0: unknown, so no stability or solver bound).
TimeStepChoice choose_time_step(const Scene& sc, double explicit_limit, std::string explicit_limit_source);
// What a run uses: the job's dt as it is, or for "auto" the rule with the power-iteration limit
// (about 60 explicit steps' work), on the run's own system about positions x...
TimeStepChoice resolve_time_step(const Scene& sc, CoupledSystem& sys, const Positions& x);
// ... or on a Stokes system of its own (FFTW_ESTIMATE plans): runs with inertia, tests, tools.
TimeStepChoice resolve_time_step(const Scene& sc);
// What the dry run and the admission checks use: for "auto", the rule with the rule of thumb.
TimeStepChoice predict_time_step(const Scene& sc);

}  // namespace ghostflow::sim
