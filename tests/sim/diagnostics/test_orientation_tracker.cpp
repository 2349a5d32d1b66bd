// The motion regime from the inclination series: tumbling past the gradient direction (with its
// half-turn period), swinging about a mean, settling towards it, or steady.
#include "sim/diagnostics/orientation_tracker.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ghostflow::sim;

namespace {

// The inclination as the section reports it: the long axis's angle folded into (-90, 90].
double folded(double deg) {
  double a = std::remainder(deg, 180.0);
  return a <= -90 ? a + 180 : a;
}

}  // namespace

TEST_CASE("a body turning clockwise at a steady rate tumbles, with the half-turn period", "[orientation]") {
  OrientationTracker tr;
  const double rate = -20;  // degrees per unit time: a half turn takes 9
  for (int i = 0; i <= 400; ++i) tr.add(0.05 * i, folded(45 + rate * 0.05 * i), 0.3);
  const auto m = tr.summary();
  REQUIRE(m);
  CHECK(m->regime == "tumbling");
  CHECK(m->rotation_deg == Approx(-400));
  CHECK(m->flips == 2);  // passes -90 at t = 6.75 and -270 at t = 15.75
  CHECK(m->late_flips == 1);  // the last half is t >= 10
  REQUIRE(m->flip_period);
  CHECK(*m->flip_period == Approx(9.0).margin(1e-9));
}

TEST_CASE("an axis that settles exponentially is steady at the end, still settling earlier", "[orientation]") {
  OrientationTracker settled, early;
  for (int i = 0; i <= 200; ++i) settled.add(0.05 * i, 15 + 30 * std::exp(-0.05 * i), 0.3);  // to t = 10
  for (int i = 0; i <= 40; ++i) early.add(0.05 * i, 15 + 30 * std::exp(-0.05 * i), 0.3);     // to t = 2
  CHECK(settled.summary()->regime == "steady");
  CHECK(settled.summary()->flips == 0);
  CHECK(early.summary()->regime == "settling");
}

TEST_CASE("a section still deforming at a constant angle is settling, not steady", "[orientation]") {
  // The first moments of a sheared sphere: the axis at 45 degrees while D grows.
  OrientationTracker tr;
  for (int i = 1; i <= 6; ++i) tr.add(0.01 * i, 45.0, 0.005 * i);
  CHECK(tr.summary()->regime == "settling");
  OrientationTracker done;
  for (int i = 1; i <= 6; ++i) done.add(0.01 * i, 45.0, 0.3 + 1e-4 * i);
  CHECK(done.summary()->regime == "steady");
}

TEST_CASE("an axis that starts on the gradient direction and swings has not flipped", "[orientation]") {
  // Tilt 90: the first section reads 90 or, by round-off, -89.999...; the capsule then turns
  // clockwise by 71 degrees to its mean of 19 degrees and swings 6 degrees about it.
  for (const double start : {90.0, -89.99999999999999, 89.99999999999999}) {
    OrientationTracker tr;
    for (int i = 0; i <= 500; ++i) {
      const double t = 0.05 * i;
      tr.add(t, folded(start + (-71 + 6 * std::sin(t)) * (1 - std::exp(-t))), 0.3);
    }
    const auto m = tr.summary();
    INFO("start " << start);
    CHECK(m->flips == 0);
    CHECK(m->regime == "swinging");
    // Read as the section reads angles, whichever side of the gradient direction it started on.
    CHECK(m->late_min_deg == Approx(13).margin(0.1));
    CHECK(m->late_max_deg == Approx(25).margin(0.1));
  }
}

TEST_CASE("an axis wavering across the gradient direction flips once, when it last crossed", "[orientation]") {
  // Turning clockwise by a degree a sample, the axis wavers 1.5 degrees either side of -90 for 40
  // samples before it goes on, and again at -270: two flips, each at its last crossing.
  OrientationTracker tr;
  double t = 0;
  std::vector<double> last_crossings;
  const auto waver = [&](double edge) {
    for (int i = 0; i < 40; ++i, t += 0.05) {
      if (i == 39) last_crossings.push_back(t - 0.025);  // halfway from edge + 1.5 to edge - 1.5
      tr.add(t, folded(i % 2 ? edge - 1.5 : edge + 1.5), 0.3);
    }
  };
  for (double a = 45; a > -88; a -= 1, t += 0.05) tr.add(t, folded(a), 0.3);
  waver(-90);
  for (double a = -92.5; a > -268; a -= 1, t += 0.05) tr.add(t, folded(a), 0.3);
  waver(-270);
  for (double a = -272.5; a > -300; a -= 1, t += 0.05) tr.add(t, folded(a), 0.3);
  const auto m = tr.summary();
  CHECK(m->flips == 2);
  CHECK(m->regime == "tumbling");
  REQUIRE(m->flip_period);
  CHECK(*m->flip_period == Approx(last_crossings[1] - last_crossings[0]).margin(1e-9));
}

TEST_CASE("an oscillation about a mean is swinging", "[orientation]") {
  OrientationTracker tr;
  for (int i = 0; i <= 400; ++i) tr.add(0.05 * i, 20 + 6 * std::sin(0.05 * i), 0.3);
  const auto m = tr.summary();
  CHECK(m->regime == "swinging");
  CHECK(m->late_max_deg - m->late_min_deg > 10);
  CHECK(m->flips == 0);
}

TEST_CASE("one sample says nothing", "[orientation]") {
  OrientationTracker tr;
  tr.add(0, 45, 0.3);
  CHECK_FALSE(tr.summary());
}

TEST_CASE("a circular section's angle is noise and is not followed", "[orientation]") {
  // A sphere at t = 0: D ~ 1e-15 and an arbitrary angle (-80 here); then the sheared sphere at 45.
  OrientationTracker tr;
  tr.add(0, -80, 1e-15);
  for (int i = 1; i <= 100; ++i) tr.add(0.05 * i, 45 - 0.01 * i, 0.02);
  const auto m = tr.summary();
  REQUIRE(m);
  CHECK(m->flips == 0);
  CHECK(m->regime != "tumbling");
}
