#pragma once
// Largest stable time step of the explicit membrane update, from the linearised step: with
// S = interpolate . Stokes . spread (symmetric positive semi-definite, the kernels being exact
// adjoints) and H the Hessian of the discrete membrane energy (every force term of the run), a
// perturbation obeys d(dX)/dt = -S H dX. Matrix-free power iteration gives the largest
// eigenvalue mu_max of S H; forward Euler and RK2 are stable for dt < 2/mu_max. It runs on the
// job's own chain (CoupledSystem::mobility and MembraneForces::force_derivative), so whatever
// the run adds (bending, another kernel) is in the estimate. Our measurements: it predicts the
// limit within a few percent, and without bending the limit scales as ~41 eta h / (K + mu)
// independently of the membrane mesh.
#include "sim/coupling/coupled_system.hpp"
#include "sim/scene.hpp"

namespace ghostflow::sim {

struct StableDtEstimate {
  double dt_max = 0;
  double mu_max = 0;
  int iterations = 0;
};

// The power iteration's cap (it stops earlier once converged); the cost model prices it.
inline constexpr int stable_dt_max_iterations = 60;

// About positions x (the initial mesh, usually).
StableDtEstimate estimate_stable_dt(CoupledSystem& sys, const Positions& x, int max_iterations = stable_dt_max_iterations);

// For a scene at t = 0, with a system of its own (FFTW_ESTIMATE plans): tests, the dry run.
StableDtEstimate estimate_stable_dt(const Scene& scene, int max_iterations = stable_dt_max_iterations);

}  // namespace ghostflow::sim
