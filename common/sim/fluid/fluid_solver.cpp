#include "sim/fluid/fluid_solver.hpp"

#include "sim/fluid/navier_stokes_solver.hpp"
#include "sim/fluid/stokes_solver.hpp"

namespace ghostflow::sim {

std::unique_ptr<FluidSolver> make_fluid_solver(const PeriodicGrid& g, const FluidOptions& o) {
  if (o.reynolds > 0.0) return make_navier_stokes_solver(g, o);
  return make_stokes_solver(g, o);
}

}  // namespace ghostflow::sim
