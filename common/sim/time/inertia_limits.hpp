#pragma once
// What an explicit Navier-Stokes step can and cannot do (reynolds > 0). The advection is explicit
// (forward Euler) and the viscous term Crank-Nicolson, so for a flow of speed U a von Neumann
// analysis of u_t + U u_x = nu u_xx gives stability only for dt <= 2 nu / U^2 (the long-wave end;
// nu = 1/Re in our units) and, for the advection to move less than a cell a step, U dt <= h. The
// cell Reynolds number Re U h says whether the grid resolves the flow's shear layers at all:
// above about 2 the central differences of the advection oscillate between cells.
// U is the shear flow's largest speed, gamma_dot L / 2 at the force planes.
#include "sim/scene.hpp"

namespace ghostflow::sim {

struct InertiaLimits {
  double speed = 0;          // U, units of gamma_dot a
  double dt_advective = 0;   // 2 / (Re U^2)
  double dt_cfl = 0;         // h / U
  double cell_reynolds = 0;  // Re U h
  double dt_max() const { return dt_advective < dt_cfl ? dt_advective : dt_cfl; }
};

// Meaningful for reynolds > 0 only.
InertiaLimits inertia_limits(const Scene& sc);

// Above this cell Reynolds number a result carries a warning that the flow is not resolved.
inline constexpr double max_resolved_cell_reynolds = 2.0;

}  // namespace ghostflow::sim
