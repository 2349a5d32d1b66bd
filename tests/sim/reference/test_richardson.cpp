// Richardson extrapolation recovers the limit and the order of a known expansion.
#include "sim/reference/richardson.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ghostflow::sim;

TEST_CASE("three levels of q = 2 + 0.5 h recover q* = 2 and order 1", "[richardson]") {
  const auto e = richardson({{0.125, 2.0625}, {0.0625, 2.03125}, {0.03125, 2.015625}}, 2.0);
  REQUIRE(e);
  REQUIRE(e->order_observed);
  CHECK(*e->order_observed == Approx(1.0).margin(1e-6));
  CHECK(e->order_used == Approx(1.0).margin(1e-6));
  CHECK(e->extrapolated == Approx(2.0).margin(1e-9));
  CHECK(e->levels == 3);
}

TEST_CASE("uneven ratios still give the order: q = 1 - 3 h^2 at h = 0.3, 0.2, 0.05", "[richardson]") {
  const auto q = [](double h) { return 1 - 3 * h * h; };
  const auto e = richardson({{0.3, q(0.3)}, {0.05, q(0.05)}, {0.2, q(0.2)}}, 1.0);  // any order of input
  REQUIRE(e);
  CHECK(*e->order_observed == Approx(2.0).margin(1e-6));
  CHECK(e->extrapolated == Approx(1.0).margin(1e-9));
}

TEST_CASE("two levels use the formal order", "[richardson]") {
  const auto e = richardson({{0.1, 1.1}, {0.05, 1.05}}, 1.0);
  REQUIRE(e);
  CHECK_FALSE(e->order_observed);
  CHECK(e->order_used == 1.0);
  CHECK(e->extrapolated == Approx(1.0));
  // The same data read as second order extrapolate less far.
  CHECK(richardson({{0.1, 1.1}, {0.05, 1.05}}, 2.0)->extrapolated == Approx(1.05 - 0.05 / 3));
}

TEST_CASE("non-monotone convergence is not believed: the formal order is used", "[richardson]") {
  const auto e = richardson({{0.4, 1.0}, {0.2, 1.2}, {0.1, 1.1}}, 1.0);
  REQUIRE(e);
  CHECK_FALSE(e->order_observed);
  CHECK(e->order_used == 1.0);
  CHECK(e->extrapolated == Approx(1.0));
}

TEST_CASE("one distinct level, or repeated ones, give no estimate", "[richardson]") {
  CHECK_FALSE(richardson({{0.1, 1.0}}, 1.0));
  CHECK_FALSE(richardson({{0.1, 1.0}, {0.1, 1.2}}, 1.0));
  CHECK_FALSE(richardson({}, 1.0));
}
