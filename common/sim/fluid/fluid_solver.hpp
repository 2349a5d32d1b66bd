#pragma once
// Periodic incompressible fluid on an N^3 grid, solved with FFTW real-to-complex transforms whose
// plans are made once per solver and reused every step.
//  - StokesSolver:       -lap u + grad p = f, div u = 0 (reynolds = 0). Holds three force and
//                        three velocity fields and no history.
//  - NavierStokesSolver: Re (du/dt + div(u u)) = -grad p + lap u + f, viscous term Crank-Nicolson
//                        in Fourier space, advection explicit (divergence form), then projection.
//                        solve() computes the velocity at the end of the step from the state and
//                        the forces without changing the state; advance() makes it the state. So
//                        a time integrator may evaluate the velocity several times within a step.
// The mean (k = 0) velocity is zero: the membrane and the force planes exert no net force.
#include "sim/fluid/fourier_symbols.hpp"
#include "sim/fluid/periodic_grid.hpp"
#include "sim/scene.hpp"
#include "sim/state_archive.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace ghostflow::sim {

class FluidSolver {
 public:
  virtual ~FluidSolver() = default;
  const PeriodicGrid& grid() const { return grid_; }
  // Force density arrays (padded real layout); zero them with clear_forces() before spreading.
  virtual double* force(int c) = 0;
  virtual void clear_forces() = 0;
  // True when solve() leaves the force arrays as they were (only what was spread is non-zero), so
  // the caller may clear just the cells it wrote instead of calling clear_forces().
  virtual bool forces_survive_solve() const { return false; }
  // Solves for the velocity produced by the current forces: for Navier-Stokes, the velocity at the
  // end of one time step from the current state. The state itself does not change.
  // `rows` (row ix * N + iy non-zero; null: all): the (x, y) rows the membrane touches, outside
  // which the forces are zero and velocity() will not be read before the next solve. A solver may
  // then skip the other rows and leave their velocity undefined (Stokes does when that is cheaper,
  // pruned_transforms.hpp). Navier-Stokes, whose velocity is its state, computes them all.
  virtual void solve(const std::vector<std::uint8_t>* rows) = 0;
  void solve() { solve(nullptr); }
  // Ends the time step: the velocity of the last solve() becomes the state (Navier-Stokes); nothing
  // for Stokes, which has no state.
  virtual void advance() {}
  // The velocity of the last solve() (before any solve: the initial state).
  virtual const double* velocity(int c) const = 0;
  virtual long bytes() const = 0;
  // Initial velocity for solvers that carry state (Navier-Stokes); Stokes has none and ignores it.
  virtual void set_initial_velocity(const std::function<double(int c, int ix, int iy, int iz)>&) {}
  // The state between steps, for a checkpoint (after advance(), never mid-step): nothing for
  // Stokes.
  virtual void save_state(StateWriter&) const {}
  virtual void load_state(StateReader&) {}

 protected:
  explicit FluidSolver(const PeriodicGrid& g) : grid_(g) {}
  PeriodicGrid grid_;
};

struct FluidOptions {
  Symbols symbols = Symbols::finite_difference;
  FftPlanning planning = FftPlanning::measure;
  int threads = 1;
  double reynolds = 0;  // > 0 selects Navier-Stokes
  double dt = 0;        // Navier-Stokes time step
};

std::unique_ptr<FluidSolver> make_fluid_solver(const PeriodicGrid& g, const FluidOptions& o);

// Bytes a solver for this grid holds (padded N^3 fields: 6 for Stokes, forces and velocity;
// 16 for Navier-Stokes, which also keeps its state in physical and Fourier space, the advection
// terms (which then hold the end-of-step modes), the end-of-step velocity and one product field).
inline long fluid_solver_bytes(const PeriodicGrid& g, bool navier_stokes) {
  return long((navier_stokes ? 16 : 6) * g.real_size() * sizeof(double));
}

}  // namespace ghostflow::sim
