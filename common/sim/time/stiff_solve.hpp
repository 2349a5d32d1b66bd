#pragma once
// The linear system of every linearly implicit step for Stokes flow: with J = S(X) dF(X) the
// velocity's response to a change of the node positions through the membrane forces (S =
// interpolate o Stokes o spread, dF = -H the force terms' Hessian-vector products),
//     (I - c J) k = b,
// solved matrix-free with restarted GMRES (Eigen's); one product is a force derivative and one
// spread/solve/interpolate, about the cost of an explicit step.
//
// Unpreconditioned on purpose: a sparse near-field mobility (I - c S_near dF) was tried and made it
// worse, because S_near does not filter the sub-grid force patterns that the kernel's own S
// filters (docs/results.md#stiff-membranes-semi_implicit-and-ros2); and deflating a few eigenvectors would not help either: the
// spectrum of I - c J at the red-cell modulus is dense, not a few outliers (of 200 Ritz values, 158
// between 100 and the largest, 1,276, at dt = 1e-3). The iterations therefore grow with c times the stiffest
// grid-resolved mode: from zero ~25 at 100x the explicit limit, ~90 at 600x (32^3); the warm
// start below (an extrapolated first guess) takes the 600x case to ~29.
#include "sim/time/time_integrator.hpp"

namespace ghostflow::sim {

// k = the solution; the report carries the relative residual |b - (I - c J) k| / |b| that GMRES
// reached and whether it is within `tolerance`. It is GMRES's own value (the Householder
// variant's residual recurrence, exact to the round-off of the basis), not a recomputed one: a
// recomputation would cost one more operator product a solve, 10 % of a typical solve.
//
// Warm start: a `k` of the right size on entry (the same stage's solutions of the last steps,
// extrapolated: first_guess.hpp) is the first guess; GMRES then only has to reduce the guess's residual
// r0 to tolerance x |b|, not |b| itself, which saves log(r0/|b|) / log(its convergence rate)
// iterations for one more operator product (r0's). The stopping criterion stays the same
// relative residual against |b|, guess or not. An empty `k` starts from zero.
LinearSolveReport solve_stiff_system(VelocityField& field, const Positions& x, double c, const std::vector<Vec3>& b,
                                     double tolerance, int max_iterations, std::vector<Vec3>& k);

}  // namespace ghostflow::sim
