#pragma once
// Largest stable time step of the explicit membrane update, from the linearised step: with
// S = interpolate . Stokes . spread (symmetric positive semi-definite, the kernels being exact
// adjoints) and H the Hessian of the discrete membrane energy, a perturbation obeys
// d(dX)/dt = -S H dX. Matrix-free power iteration (H v by central differences of the forces)
// gives the largest eigenvalue mu_max; forward Euler and RK2 are stable for dt < 2/mu_max.
// physics.md: this predicts the measured limit within a few percent, and the limit scales as
// ~41 eta h / (K + mu) independently of the membrane mesh.
#include "mesh.hpp"
#include "scene.hpp"
#include "strain_energy.hpp"

namespace ghostflow::sim {

struct StableDtEstimate {
  double dt_max = 0;
  double mu_max = 0;
  int iterations = 0;
};

StableDtEstimate estimate_stable_dt(const TriMesh& mesh_in_box, const StrainEnergy& law,
                                    const DomainSpec& domain, const NumericsSpec& numerics,
                                    int max_iterations = 60);

}  // namespace ghostflow::sim
