#include "sim/time/semi_implicit.hpp"

#include "sim/time/integrator_traits.hpp"

#include "sim/time/stiff_solve.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::sim {

void SemiImplicitEuler::end_step(VelocityField& field, Positions& x, double dt) {
  // Solved for the velocity k = dX/dt, whose right-hand side is u(X^n) itself.
  guess_.predict(k_);
  report_ = solve_stiff_system(field, x, dt, u_, tolerance_, max_iterations_, k_);
  if (!report_.converged) return;
  guess_.record(k_);
  for (std::size_t n = 0; n < x.size(); ++n) x[n] += dt * k_[n];
  field.end_step();
}

void Rosenbrock2::end_step(VelocityField& field, Positions& x, double dt) {
  const double gamma = integrator_traits(Integrator::ros2).solve_shift;  // 1 + 1/sqrt(2)
  const std::size_t nn = x.size();
  guess1_.predict(k1_);
  report_ = solve_stiff_system(field, x, gamma * dt, u_, tolerance_, max_iterations_, k1_);
  if (!report_.converged) return;

  x_stage_.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) x_stage_[n] = x[n] + dt * k1_[n];
  field.velocity(x_stage_, u2_, u2_mem_);
  b2_.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) b2_[n] = u2_[n] - 2 * k1_[n];
  // The operator is linearised at X^n, as for k1 (the W-method's one matrix a step).
  guess2_.predict(k2_);
  const LinearSolveReport second = solve_stiff_system(field, x, gamma * dt, b2_, tolerance_, max_iterations_, k2_);
  report_.solves = 2;
  report_.iterations += second.iterations;
  report_.residual = std::max(report_.residual, second.residual);
  report_.converged = second.converged;
  if (!report_.converged) return;
  guess1_.record(k1_);
  guess2_.record(k2_);
  for (std::size_t n = 0; n < nn; ++n) x[n] += dt * (1.5 * k1_[n] + 0.5 * k2_[n]);
  field.end_step();
}

}  // namespace ghostflow::sim
