#pragma once
// The coupled fluid-membrane system of one job and the velocity of its nodes, one evaluation being
// the hot path of a step: membrane forces -> spread -> fluid solve -> interpolate (+ the driver's
// undisturbed shear). The time integrator (time_integrator.hpp) calls it as a VelocityField; the
// stable-dt estimate and the implicit step use its mobility, the same spread/solve/interpolate
// chain applied to a given force. Optional phase timers let the benchmark measure exactly this code.
#include "sim/fluid/fluid_solver.hpp"
#include "sim/coupling/ib_coupling.hpp"
#include "sim/membrane/membrane_forces.hpp"
#include "sim/scene.hpp"
#include "sim/fluid/shear_driver.hpp"
#include "sim/run/simulation.hpp"
#include "sim/time/time_integrator.hpp"

#include <memory>

namespace ghostflow::sim {

// Milliseconds spent in each phase, accumulated over calls.
struct PhaseTimes {
  double forces = 0, spread = 0, fluid = 0, interpolate = 0;
};

class CoupledSystem final : public VelocityField {
 public:
  // `capsule_meshes`: build_capsule_meshes(sc), whose nodes make the global array in that order;
  // the membrane's terms take their stress-free shapes (rest_shapes: the same unless inflated).
  CoupledSystem(const Scene& sc, const std::vector<TriMesh>& capsule_meshes, WorkCounters& work);

  // u = full node velocity; u_mem = the part induced by the membrane forces.
  void velocity(const Positions& x, std::vector<Vec3>& u, std::vector<Vec3>& u_mem) override {
    velocity(x, u, u_mem, nullptr);
  }
  void velocity(const Positions& x, std::vector<Vec3>& u, std::vector<Vec3>& u_mem, PhaseTimes* times);
  void end_step() override { fluid_->advance(); }

  // u = S(x) f: the Stokes velocity at the nodes x that the node forces f alone produce (no
  // driver), through the run's own kernel and, for a Stokes job, its own fluid solver. A
  // Navier-Stokes job builds a Stokes solver for this on first use (the linearised explicit step
  // is a Stokes one).
  void mobility(const Positions& x, const std::vector<Vec3>& f, std::vector<Vec3>& u);
  // out = S(x) dF(x)[v]: the membrane's force derivative along v through the mobility.
  void linear_response(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) override;

  // The fluid's state between steps (Navier-Stokes; nothing for Stokes), for a checkpoint.
  void save_state(StateWriter& w) const { fluid_->save_state(w); }
  void load_state(StateReader& r) { fluid_->load_state(r); }

  bool navier_stokes() const { return sc_.flow.reynolds > 0; }
  MembraneForces& membrane() { return membrane_; }
  const MembraneForces& membrane() const { return membrane_; }
  const PeriodicGrid& grid() const { return grid_; }

 private:
  // Returns the force arrays of `fluid` to zero: where the last stencils wrote if the solver kept
  // them (Stokes), the whole grid otherwise.
  void clear_forces(FluidSolver& fluid);

  const Scene& sc_;
  PeriodicGrid grid_;
  ShearDriver driver_;
  MembraneForces membrane_;
  IbCoupling ib_;
  std::unique_ptr<FluidSolver> fluid_;
  std::unique_ptr<FluidSolver> stokes_for_mobility_;  // Navier-Stokes jobs only, built on demand
  WorkCounters& work_;
  std::vector<Vec3> force_, dforce_;
  std::vector<double> u_bg_;
  bool located_ = false;  // the force arrays are zero until the first spread
  Positions located_x_;   // where mobility() last located the stencils (empty: not its own)
};

}  // namespace ghostflow::sim
