#pragma once
// Tank-treading period from eqs 35-37: elements crossing the plane of shear in two configurations
// dt apart give angular positions phi^1, phi^2 about the section centroid; the angular velocity
// (phi^2 - phi^1)/dt as a function of (phi^1 + phi^2)/2 is integrated around the loop with
// periodic wrap-around. The period is returned positive (the sense of rotation is clockwise
// for a positive shear rate).
#include "sim/types.hpp"

#include <optional>

namespace ghostflow::sim {

struct TankTreading {
  double period = 0;
  int elements = 0;  // elements that crossed the plane in both configurations
};

std::optional<TankTreading> tank_treading_period(const Positions& x_before, const Positions& x_after,
                                                 const std::vector<Triangle>& tris, double dt);

}  // namespace ghostflow::sim
