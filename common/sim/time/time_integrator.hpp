#pragma once
// Time integrators of the membrane nodes, after IBAMR's IBStrategy steps (forwardEulerStep,
// midpointStep), our names. An integrator owns its stage buffers and calls a velocity field that
// depends on the positions only. A step is two calls, so that the run can look at the start-of-step
// velocity before anything moves (the stability watch):
//   begin_step(field, x)    evaluates u(x^n) and returns its membrane part;
//   end_step(field, x, dt)  moves x to x^{n+1} (more evaluations for multi-stage schemes), then
//                           ends the field's step (a Navier-Stokes fluid takes its new state).
// The linearly implicit steps (semi_implicit.hpp) solve linear systems each step.
// Which integrator may run with which flow is a spec-layer rule (rk2 is Stokes-only); the engine
// asserts it in check_scene.
#include "sim/scene.hpp"
#include "sim/state_archive.hpp"
#include "sim/types.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace ghostflow::sim {

class VelocityField {
 public:
  virtual ~VelocityField() = default;
  // u = the full velocity of the nodes at positions x; u_mem = the part the membrane forces
  // induce. Pure in x within a step: a fluid with a state reads it and does not change it.
  virtual void velocity(const Positions& x, std::vector<Vec3>& u, std::vector<Vec3>& u_mem) = 0;
  // Ends the time step: a fluid with a state makes the last velocity() its new state.
  virtual void end_step() {}
  // out = S(x) dF(x)[v]: the velocity the change of the membrane forces along v induces, the
  // linearisation an implicit step solves with. A field that cannot linearise (none today) keeps
  // the default, which throws.
  virtual void linear_response(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out);
};

// What the last step's linear solve did (implicit integrators only).
struct LinearSolveReport {
  int solves = 1;      // linear systems solved in the step
  int iterations = 0;  // summed over them
  double residual = 0;  // |b - A dx| / |b| reached (GMRES's residual)
  bool converged = true;
};

// What an integrator is (its name, order, evaluations a step, ...) is its row of
// integrator_traits.hpp; this is what it does.
class TimeIntegrator {
 public:
  virtual ~TimeIntegrator() = default;

  const std::vector<Vec3>& begin_step(VelocityField& field, const Positions& x) {
    field.velocity(x, u_, u_mem_);
    return u_mem_;
  }
  virtual void end_step(VelocityField& field, Positions& x, double dt) = 0;
  // The last step's linear solve; nullopt for an explicit integrator. A step whose solve did not
  // converge leaves x unchanged and says so here.
  virtual std::optional<LinearSolveReport> last_solve() const { return std::nullopt; }
  // What a step carries over to the next beyond the positions (the implicit steps' last
  // solutions, their solves' first guesses), for a checkpoint; nothing for the explicit ones.
  virtual void save_state(StateWriter&) const {}
  virtual void load_state(StateReader&) {}

 protected:
  std::vector<Vec3> u_, u_mem_;  // at the start of the step
};

// Forward Euler, eq 10: x^{n+1} = x^n + dt u(x^n).
class ForwardEuler final : public TimeIntegrator {
 public:
  void end_step(VelocityField& field, Positions& x, double dt) override;
};

// Heun's method (explicit trapezoidal RK2): second order, the same real-axis stability interval as
// Euler, two evaluations a step.
class Heun final : public TimeIntegrator {
 public:
  void end_step(VelocityField& field, Positions& x, double dt) override;

 private:
  Positions x_stage_;
  std::vector<Vec3> u2_, u2_mem_;
};

// `numerics` chooses the integrator and, for the semi-implicit one, its Krylov solve.
std::unique_ptr<TimeIntegrator> make_time_integrator(const NumericsSpec& numerics);

}  // namespace ghostflow::sim
