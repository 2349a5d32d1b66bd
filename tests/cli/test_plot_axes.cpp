// client-cli/plot_axes: ticks at 1, 2 or 5 times a power of ten, covering the data.
#include "plot_axes.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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

TEST_CASE("a short log axis ends and ticks on 1-2-5 values, a long one on decades", "[cli][plot]") {
  using ghostflow::cli::log_axis;
  const auto short_axis = log_axis(2.5, 30);  // within 2 .. 50, not stretched to 1 .. 100
  CHECK(short_axis.log);
  CHECK(short_axis.lo == Approx(2));
  CHECK(short_axis.hi == Approx(50));
  REQUIRE(short_axis.ticks.size() == 5);
  const double expected[] = {2, 5, 10, 20, 50};
  for (std::size_t i = 0; i < 5; ++i) CHECK(short_axis.ticks[i] == Approx(expected[i]));
  CHECK(short_axis.label(0.02) == "0.02");
  CHECK(short_axis.label(1e-5) == "1e-05");

  // Exact 1-2-5 values stay themselves despite log10's rounding.
  const auto exact = log_axis(10, 100);
  CHECK(exact.lo == Approx(10));
  CHECK(exact.hi == Approx(100));
  CHECK(exact.ticks.size() == 4);  // 10 20 50 100

  const auto decades = log_axis(0.003, 0.2);  // 0.001 .. 1: three decades, powers of ten only
  REQUIRE(decades.ticks.size() == 4);
  CHECK(decades.ticks.front() == Approx(0.001));
  CHECK(decades.ticks.back() == Approx(1));
  CHECK(decades.lo == Approx(0.001));
  CHECK(decades.hi == Approx(1));

  const auto wide = log_axis(1e-9, 1e3);  // twelve decades: every other one
  CHECK(wide.ticks.size() == 7);
  CHECK(wide.hi >= 1e3);
  CHECK(wide.lo <= 1e-9);

  // One value gets a range around it, not an axis that starts or ends on it.
  const auto single = log_axis(1000, 1000);
  CHECK(single.lo < 1000);
  CHECK(single.hi > 1000);
  CHECK(std::find_if(single.ticks.begin(), single.ticks.end(), [](double t) { return std::abs(t - 1000) < 1e-6; }) !=
        single.ticks.end());
}

TEST_CASE("a log axis of nothing positive falls back to 1 .. 10, and a log scale maps ratios", "[cli][plot]") {
  using ghostflow::cli::log_axis;
  using ghostflow::cli::LogScale;
  for (const auto& [lo, hi] : {std::pair{0.0, 1.0}, std::pair{-1.0, 5.0}, std::pair{double(NAN), 2.0}}) {
    const auto a = log_axis(lo, hi);
    CHECK(a.lo == Approx(1));
    CHECK(a.hi == Approx(10));
  }
  const LogScale s{0.001, 1, 300, 0};
  CHECK(s(0.001) == Approx(300));
  CHECK(s(1) == Approx(0));
  CHECK(s(0.01) == Approx(200));  // one decade of three
  CHECK(s(0.1) - s(0.01) == Approx(s(0.01) - s(0.001)));
}
