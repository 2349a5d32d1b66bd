#include "sim/reference/richardson.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::sim {

namespace {

// Distinct h, coarse to fine, each with the mean q of its levels.
std::vector<RefinementLevel> distinct_levels(std::vector<RefinementLevel> levels) {
  // Unusable levels go first: a NaN h would break the ordering the sort relies on.
  std::erase_if(levels, [](const RefinementLevel& l) { return !(l.h > 0) || !std::isfinite(l.h) || !std::isfinite(l.q); });
  std::sort(levels.begin(), levels.end(), [](const auto& a, const auto& b) { return a.h > b.h; });
  std::vector<RefinementLevel> out;
  std::vector<int> count;
  for (const auto& l : levels) {
    if (!out.empty() && std::abs(out.back().h - l.h) <= 1e-12 * l.h) {
      out.back().q += l.q;
      ++count.back();
    } else {
      out.push_back(l);
      count.push_back(1);
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].q /= count[i];
  return out;
}

// The p with (h1^p - h2^p)/(h2^p - h3^p) = ratio, for h1 > h2 > h3: that quotient grows with p,
// so bisection finds it when it lies in the believed window.
std::optional<double> observed_order(const RefinementLevel& a, const RefinementLevel& b, const RefinementLevel& c) {
  const double d12 = a.q - b.q, d23 = b.q - c.q;
  if (d23 == 0 || d12 / d23 <= 0) return std::nullopt;  // not converging monotonically
  const double ratio = d12 / d23;
  const auto f = [&](double p) {
    return (std::pow(a.h, p) - std::pow(b.h, p)) / (std::pow(b.h, p) - std::pow(c.h, p)) - ratio;
  };
  double lo = min_believed_order, hi = max_believed_order;
  if (f(lo) > 0 || f(hi) < 0) return std::nullopt;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::optional<RichardsonEstimate> richardson(std::vector<RefinementLevel> levels, double formal_order) {
  const auto l = distinct_levels(std::move(levels));
  if (l.size() < 2) return std::nullopt;
  RichardsonEstimate e;
  e.levels = int(l.size());
  const std::size_t n = l.size();
  if (n >= 3) e.order_observed = observed_order(l[n - 3], l[n - 2], l[n - 1]);
  e.order_used = e.order_observed.value_or(formal_order);
  const auto& coarse = l[n - 2];
  const auto& fine = l[n - 1];
  const double r = std::pow(coarse.h / fine.h, e.order_used);
  e.extrapolated = fine.q + (fine.q - coarse.q) / (r - 1);
  return e;
}

}  // namespace ghostflow::sim
