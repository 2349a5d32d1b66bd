#pragma once
#include "sim/fluid/fluid_solver.hpp"

namespace ghostflow::sim {
std::unique_ptr<FluidSolver> make_navier_stokes_solver(const PeriodicGrid& g, const FluidOptions& o);
}
