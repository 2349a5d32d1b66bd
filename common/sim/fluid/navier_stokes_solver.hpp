#pragma once
#include "sim/fluid/fluid_solver.hpp"

namespace ghostflow::sim {
// The Navier-Stokes solver (reynolds > 0): Crank-Nicolson viscous term, explicit advection.
std::unique_ptr<FluidSolver> make_navier_stokes_solver(const PeriodicGrid& g, const FluidOptions& o);
}
