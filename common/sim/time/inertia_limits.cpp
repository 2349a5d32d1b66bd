#include "sim/time/inertia_limits.hpp"

#include <limits>

namespace ghostflow::sim {

InertiaLimits inertia_limits(const Scene& sc) {
  InertiaLimits l;
  const double h = sc.domain.box / sc.domain.grid;
  l.speed = 0.5 * sc.flow.shear_rate * sc.domain.box;
  const double re = sc.flow.reynolds;
  l.dt_advective = re > 0 ? 2.0 / (re * l.speed * l.speed) : std::numeric_limits<double>::infinity();
  l.dt_cfl = h / l.speed;
  l.cell_reynolds = re * l.speed * h;
  return l;
}

}  // namespace ghostflow::sim
