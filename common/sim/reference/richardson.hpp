#pragma once
// Richardson extrapolation of a refinement study: runs of one scene at decreasing resolution
// parameter h (grid spacing, element size, time step) give q(h) = q* + C h^p + ...; three or more
// levels also give the observed order p. This is the `richardson` reference of a sweep's results.
#include <optional>
#include <vector>

namespace ghostflow::sim {

struct RefinementLevel {
  double h = 0;  // the refined parameter: box/N, 1/n, dt (any scale: only ratios matter)
  double q = 0;  // the quantity at that level
};

struct RichardsonEstimate {
  double extrapolated = 0;               // q*
  double order_used = 0;                 // p used for q*
  std::optional<double> order_observed;  // from the three finest levels, where they give one
  int levels = 0;                        // distinct h used
};

// Orders outside this window are not believed (noise, non-monotone convergence, a level outside
// the asymptotic range): the formal order of the method is used instead.
inline constexpr double min_believed_order = 0.5, max_believed_order = 4.0;

// Needs two distinct h at least; levels with the same h are averaged. `formal_order`: the
// method's order in h (1 for the immersed boundary grid and forward Euler, 2 for RK2).
std::optional<RichardsonEstimate> richardson(std::vector<RefinementLevel> levels, double formal_order);

}  // namespace ghostflow::sim
