// client-cli/plot_axes: ticks at 1, 2 or 5 times a power of ten, covering the data.
#include "plot_axes.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using ghostflow::cli::nice_axis;
using ghostflow::cli::Scale;

namespace {

bool is_nice(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
  for (const double m : {1.0, 2.0, 5.0})
    if (std::abs(mantissa - m) < 1e-9) return true;
  return false;
}

}  // namespace

TEST_CASE("axis ticks are nice numbers that cover the data", "[cli][plot]") {
  const struct { double lo, hi; } ranges[] = {{0, 0.2}, {0, 0.0173}, {-45, 45}, {12.3, 47.9}, {0, 10}, {1e-5, 3e-5}, {0.1, 0.1}};
  for (const auto& r : ranges) {
    INFO(r.lo << " .. " << r.hi);
    const auto a = nice_axis(r.lo, r.hi, 6);
    CHECK(is_nice(a.step));
    CHECK(a.lo <= r.lo + 1e-9 * a.step);
    CHECK(a.hi >= r.hi - 1e-9 * a.step);  // floating-point multiples of the step
    CHECK(a.ticks.size() >= 3);
    CHECK(a.ticks.size() <= 12);
    CHECK(a.ticks.front() == Approx(a.lo));
    CHECK(a.ticks.back() == Approx(a.hi));
  }
}

TEST_CASE("tick labels have just the decimals the step needs", "[cli][plot]") {
  const auto a = nice_axis(0, 0.2, 6);  // step 0.05 or 0.04 -> 2 decimals
  CHECK(a.label(0.1) == (a.decimals == 2 ? "0.10" : "0.1"));
  CHECK(nice_axis(0, 50, 6).label(10) == "10");
  CHECK(nice_axis(-1, 1, 5).label(-1e-17) == "0.0");  // no "-0.0" from rounding
}

TEST_CASE("a flat or empty range still gets an axis", "[cli][plot]") {
  const auto flat = nice_axis(0, 0, 5);
  CHECK(flat.hi > flat.lo);
  const auto nan = nice_axis(NAN, 1, 5);
  CHECK(std::isfinite(nan.lo));
  CHECK(std::isfinite(nan.hi));
}

TEST_CASE("a scale maps data to drawing coordinates, upside down for y", "[cli][plot]") {
  const Scale y{0, 1, 300, 100};
  CHECK(y(0) == 300);
  CHECK(y(1) == 100);
  CHECK(y(0.5) == 200);
}
