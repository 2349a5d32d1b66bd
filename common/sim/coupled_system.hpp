#pragma once
// The coupled fluid-membrane system of one job and the velocity of its nodes, one evaluation being
// the hot path of a step: membrane forces -> spread -> fluid solve -> interpolate (+ the driver's
// undisturbed shear). Optional phase timers let the benchmark measure exactly this code.
#include "fluid_solver.hpp"
#include "ib_coupling.hpp"
#include "membrane_model.hpp"
#include "scene.hpp"
#include "shear_driver.hpp"
#include "simulation.hpp"

#include <memory>

namespace ghostflow::sim {

// Milliseconds spent in each phase, accumulated over calls.
struct PhaseTimes {
  double forces = 0, spread = 0, fluid = 0, interpolate = 0;
};

class CoupledSystem {
 public:
  CoupledSystem(const Scene& sc, const TriMesh& mesh, WorkCounters& work);

  // u = full node velocity; u_mem = the part induced by the membrane forces.
  void velocity(const Positions& x, std::vector<Vec3>& u, std::vector<Vec3>& u_mem,
                PhaseTimes* times = nullptr);

  bool navier_stokes() const { return sc_.flow.reynolds > 0; }
  MembraneModel& membrane() { return membrane_; }
  const PeriodicGrid& grid() const { return grid_; }

 private:
  const Scene& sc_;
  PeriodicGrid grid_;
  ShearDriver driver_;
  MembraneModel membrane_;
  IbCoupling ib_;
  std::unique_ptr<FluidSolver> fluid_;
  WorkCounters& work_;
  std::vector<Vec3> force_;
  std::vector<double> u_bg_;
  bool located_ = false;  // the force arrays are zero until the first spread
};

}  // namespace ghostflow::sim
