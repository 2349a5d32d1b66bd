#include "plot_axes.hpp"

#include <cmath>
#include <cstdio>

namespace ghostflow::cli {

namespace {

// The smallest of 1, 2, 5 (times 10^k) that is >= raw.
double nice_step(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw * (1 - 1e-9)) return m * p;
  return 10 * p;
}

}  // namespace

std::string Axis::label(double v) const {
  if (log) {
    // 0.001, 0.02, 100, 1e+05: %g keeps short decades plain and long ones short.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  if (std::abs(v) < step * 1e-6) v = 0;  // no "-0.00" from rounding at zero
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

Axis nice_axis(double lo, double hi, int target_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = lo == 0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  Axis a;
  a.step = nice_step((hi - lo) / std::max(1, target_ticks - 1));
  a.lo = std::floor(lo / a.step + 1e-9) * a.step;
  a.hi = std::ceil(hi / a.step - 1e-9) * a.step;
  const int n = static_cast<int>(std::lround((a.hi - a.lo) / a.step));
  for (int i = 0; i <= n; ++i) a.ticks.push_back(a.lo + i * a.step);
  a.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(a.step) + 1e-9)));
  return a;
}

Axis log_axis(double lo, double hi) {
  if (!(lo > 0) || !(hi > 0) || !std::isfinite(lo) || !std::isfinite(hi)) lo = 1, hi = 10;
  if (lo > hi) std::swap(lo, hi);
  if (hi <= lo * (1 + 1e-9)) lo /= 3, hi *= 3;  // one value: a range around it, not on an edge
  // Decade exponents, with a tolerance so that 1000 stays 10^3 despite log10's rounding.
  const int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  const int k1 = std::max(k0 + 1, static_cast<int>(std::ceil(std::log10(hi) - 1e-9)));
  const int decades = k1 - k0;
  Axis a;
  a.log = true;
  a.decimals = 0;
  if (decades <= 2) {
    // Short: ends and ticks at 1, 2, 5 times a power of ten, so that data within one decade
    // does not shrink into a corner of a wider one.
    a.step = 1;
    std::vector<double> candidates;
    for (int k = k0; k <= k1; ++k)
      for (const double m : {1.0, 2.0, 5.0}) candidates.push_back(m * std::pow(10.0, k));
    a.lo = candidates.front();
    for (const double c : candidates)
      if (c <= lo * (1 + 1e-9)) a.lo = c;
    a.hi = candidates.back();
    for (auto it = candidates.rbegin(); it != candidates.rend(); ++it)
      if (*it >= hi * (1 - 1e-9)) a.hi = *it;
    for (const double c : candidates)
      if (c >= a.lo && c <= a.hi) a.ticks.push_back(c);
    return a;
  }
  a.step = std::ceil(decades / 8.0);
  a.lo = std::pow(10.0, k0);
  int k = k0;
  for (; k < k1; k += static_cast<int>(a.step)) a.ticks.push_back(std::pow(10.0, k));
  a.ticks.push_back(std::pow(10.0, k));  // the first tick at or past hi ends the axis
  a.hi = a.ticks.back();
  return a;
}

double LogScale::operator()(double v) const {
  return r0 + (std::log10(v) - std::log10(d0)) * (r1 - r0) / (std::log10(d1) - std::log10(d0));
}

}  // namespace ghostflow::cli
