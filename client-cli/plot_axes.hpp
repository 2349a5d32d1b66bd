#pragma once
// Axis ranges and ticks a person would draw by hand: steps of 1, 2 or 5 times a power of ten,
// the range widened to whole steps, labels with just enough decimals to tell ticks apart.
#include <string>
#include <vector>

namespace ghostflow::cli {

struct Axis {
  double lo = 0, hi = 1, step = 0.2;
  std::vector<double> ticks;  // lo, lo + step, ..., hi
  int decimals = 1;
  std::string label(double v) const;  // a tick's text
};

// An axis covering [lo, hi] with about `target_ticks` ticks. A degenerate range (lo == hi, or
// non-finite ends) gets a small one around the value so that a flat curve still shows.
Axis nice_axis(double lo, double hi, int target_ticks = 6);

// Linear map from data to drawing coordinates (the y map runs downwards in SVG).
struct Scale {
  double d0, d1, r0, r1;
  double operator()(double v) const { return r0 + (v - d0) * (r1 - r0) / (d1 - d0); }
};

}  // namespace ghostflow::cli
