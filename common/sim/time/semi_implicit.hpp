#pragma once
// Linearly implicit steps for stiff membranes in Stokes flow. The node velocity is linear in the
// membrane force, u(X) = u_shear(X) + S(X) F(X); with J = S dF its response to moving the nodes
// through the forces (stiff_solve.hpp), each step solves systems (I - c J) k = b instead of
// resolving the stiffest membrane mode in time. The shear and the change of S with X stay
// explicit, so both steps are "W-methods": their order holds with this approximate Jacobian.
//
//   semi_implicit  linearly implicit Euler: (I - dt J) dX = dt u(X^n). First order, L-stable.
//   ros2           the two-stage Rosenbrock-W method ROS2 (Verwer, Spee, Blom & Hundsdorfer, SIAM
//                  J. Sci. Comput. 20, 1999), gamma = 1 + 1/sqrt(2):
//                    (I - gamma dt J) k1 = u(X^n)
//                    (I - gamma dt J) k2 = u(X^n + dt k1) - 2 k1
//                    X^{n+1} = X^n + dt (3/2 k1 + 1/2 k2)
//                  Second order for any J, L-stable; two solves with one matrix and two velocity
//                  evaluations a step.
// Both are Stokes-only (the spec refuses them for reynolds > 0). A step whose solve misses its
// tolerance is not taken: X is unchanged and last_solve() says so, so the run fails with a
// diagnosis instead of taking an inaccurate step.
#include "sim/time/first_guess.hpp"
#include "sim/time/time_integrator.hpp"

namespace ghostflow::sim {

// What both steps share: the solve's settings and the last step's report.
class LinearlyImplicitStep : public TimeIntegrator {
 public:
  LinearlyImplicitStep(double tolerance, int max_iterations) : tolerance_(tolerance), max_iterations_(max_iterations) {}
  std::optional<LinearSolveReport> last_solve() const override { return report_; }

 protected:
  double tolerance_;
  int max_iterations_;
  LinearSolveReport report_;
};

class SemiImplicitEuler final : public LinearlyImplicitStep {
 public:
  using LinearlyImplicitStep::LinearlyImplicitStep;
  void end_step(VelocityField& field, Positions& x, double dt) override;
  void save_state(StateWriter& w) const override { guess_.save(w); }
  void load_state(StateReader& r) override { guess_.load(r); }

 private:
  std::vector<Vec3> k_;  // the step's velocity dX/dt
  FirstGuess guess_;     // from the last two steps' velocities
};

// last_solve(): both solves, iterations summed, the larger residual.
class Rosenbrock2 final : public LinearlyImplicitStep {
 public:
  using LinearlyImplicitStep::LinearlyImplicitStep;
  void end_step(VelocityField& field, Positions& x, double dt) override;
  void save_state(StateWriter& w) const override {
    guess1_.save(w);
    guess2_.save(w);
  }
  void load_state(StateReader& r) override {
    guess1_.load(r);
    guess2_.load(r);
  }

 private:
  Positions x_stage_;
  std::vector<Vec3> k1_, k2_;  // the step's stages
  FirstGuess guess1_, guess2_;  // each from the last two steps' same stage
  std::vector<Vec3> b2_, u2_, u2_mem_;
};

}  // namespace ghostflow::sim
