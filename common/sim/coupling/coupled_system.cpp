#include "sim/coupling/coupled_system.hpp"

#include "sim/membrane/initial_mesh.hpp"

#include <chrono>

namespace ghostflow::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Adds the milliseconds since `t0` to `slot` (when timing) and restarts the clock.
void lap(PhaseTimes* times, double PhaseTimes::*slot, Clock::time_point& t0) {
  if (!times) return;
  const auto now = Clock::now();
  times->*slot += std::chrono::duration<double, std::milli>(now - t0).count();
  t0 = now;
}

}  // namespace

CoupledSystem::CoupledSystem(const Scene& sc, const std::vector<TriMesh>& capsule_meshes, WorkCounters& work)
    : sc_(sc),
      grid_(sc.domain.grid, sc.domain.box),
      driver_(sc.flow.driver, grid_, sc.numerics.symbols, sc.numerics.kernel, sc.flow.shear_rate),
      membrane_(rest_shapes(sc, capsule_meshes), sc.capsules, sc.numerics.threads),
      ib_(grid_, sc.numerics.kernel, sc.numerics.threads),
      work_(work) {
  FluidOptions fo;
  fo.symbols = sc.numerics.symbols;
  fo.planning = sc.numerics.planning;
  fo.threads = sc.numerics.threads;
  fo.reynolds = sc.flow.reynolds;
  fo.dt = sc.time.dt;
  fluid_ = make_fluid_solver(grid_, fo);
  if (navier_stokes()) {
    // The capsule is held until the flow is developed: the developed force-plane flow is the
    // saw-tooth itself (advection of a unidirectional u(y) vanishes), so start from it.
    const auto& prof = driver_.profile();
    fluid_->set_initial_velocity([&](int c, int, int iy, int) { return c == 0 ? prof[iy] : 0.0; });
  }
  work_.fluid_bytes = fluid_->bytes();
  work_.plane_force_bytes = driver_.bytes();
}

void CoupledSystem::velocity(const Positions& x, std::vector<Vec3>& u, std::vector<Vec3>& u_mem,
                             PhaseTimes* times) {
  auto t0 = Clock::now();
  membrane_.forces(x, force_);
  ++work_.force_evaluations;
  lap(times, &PhaseTimes::forces, t0);
  clear_forces(*fluid_);
  ib_.locate(x);
  located_x_.clear();  // the mobility's cache no longer describes the stencils
  located_ = true;
  ib_.spread(force_, *fluid_);
  ++work_.spreads;
  if (navier_stokes()) driver_.add_plane_forces(fluid_->force(0));
  lap(times, &PhaseTimes::spread, t0);
  // Stokes: the forces are where the stencils spread them, the velocity read where they interpolate.
  fluid_->solve(navier_stokes() ? nullptr : &ib_.covered_rows());
  ++work_.fluid_solves;
  lap(times, &PhaseTimes::fluid, t0);
  ib_.interpolate(*fluid_, u);
  ++work_.interpolations;
  u_mem.resize(u.size());
  // The driver's velocity at the nodes: the force-plane saw-tooth through the cached kernel
  // weights (exactly what interpolating the grid field would give), or the exact imposed shear.
  const bool planes = sc_.flow.driver == Driver::force_planes;
  if (planes) ib_.interpolate_profile_y(driver_.profile(), u_bg_);
#pragma omp parallel for num_threads(sc_.numerics.threads) schedule(static)
  for (std::size_t n = 0; n < u.size(); ++n) {
    const double ub = planes ? u_bg_[n] : driver_.velocity_at(x[n]);
    if (navier_stokes()) {
      u_mem[n] = u[n] - Vec3(ub, 0, 0);
    } else {
      // Stokes is linear: the driver's flow is added at the nodes, not solved again each step.
      u_mem[n] = u[n];
      u[n].x() += ub;
    }
  }
  lap(times, &PhaseTimes::interpolate, t0);
}

void CoupledSystem::clear_forces(FluidSolver& fluid) {
  if (fluid.forces_survive_solve() && located_)
    ib_.zero_touched(fluid.force(0), fluid.force(1), fluid.force(2));
  else
    fluid.clear_forces();
}

void CoupledSystem::mobility(const Positions& x, const std::vector<Vec3>& f, std::vector<Vec3>& u) {
  FluidSolver* fluid = fluid_.get();
  if (navier_stokes()) {
    if (!stokes_for_mobility_) {
      FluidOptions fo;
      fo.symbols = sc_.numerics.symbols;
      fo.planning = FftPlanning::estimate;  // a diagnosis or an estimate, not the hot path
      fo.threads = sc_.numerics.threads;
      stokes_for_mobility_ = make_fluid_solver(grid_, fo);
    }
    fluid = stokes_for_mobility_.get();
    // The job's own steps locate nodes in between, so the cells this solver last wrote are not
    // known here: clear it all (a diagnosis, not the hot path).
    fluid->clear_forces();
  } else {
    // The last spread into the job's solver used the last located stencils.
    clear_forces(*fluid);
  }
  // An implicit step's GMRES applies the mobility at one X a hundred times: its stencils are
  // located once (comparing the positions costs far less than the kernel weights).
  if (!located_ || x != located_x_) {
    ib_.locate(x);
    located_x_ = x;
  }
  located_ = true;
  ib_.spread(f, *fluid);
  fluid->solve(&ib_.covered_rows());
  ib_.interpolate(*fluid, u);
}

void CoupledSystem::linear_response(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) {
  membrane_.force_derivative(x, v, dforce_);
  mobility(x, dforce_, out);
}

}  // namespace ghostflow::sim
