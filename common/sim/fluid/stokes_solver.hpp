#pragma once
#include "sim/fluid/fluid_solver.hpp"

namespace ghostflow::sim {
// The Stokes solver (reynolds = 0): no state, Green's function applied row by row in Fourier space.
std::unique_ptr<FluidSolver> make_stokes_solver(const PeriodicGrid& g, const FluidOptions& o);
}
