#include "sim/fluid/fourier_symbols.hpp"

#include <cmath>

namespace ghostflow::sim {

AxisSymbols axis_symbols(Symbols kind, int n, double h, int count) {
  AxisSymbols s;
  s.d.resize(count);
  s.lap.resize(count);
  s.keep.resize(count, 1);
  const double L = n * h;
  for (int m = 0; m < count; ++m) {
    const int signed_m = m <= n / 2 ? m : m - n;
    const double k = 2.0 * M_PI * signed_m / L;
    if (kind == Symbols::finite_difference) {
      s.d[m] = std::sin(k * h) / h;
      const double sh = std::sin(0.5 * k * h);
      s.lap[m] = 4.0 * sh * sh / (h * h);
    } else {
      const bool nyquist = (2 * m == n);
      s.d[m] = nyquist ? 0.0 : k;
      s.lap[m] = k * k;
      s.keep[m] = nyquist ? 0 : 1;
    }
  }
  return s;
}

}  // namespace ghostflow::sim
