// Long validation runs (ctest label `long`) of the 2:1 oblate capsule's motion: its rigid limit
// against Jeffery's orbit, and the two regimes it shows at viscosity ratio 1 without bending,
// tumbling at low capillary number and swinging at higher (Dupont et al., J. Fluid Mech. 2016),
// read from both the inclination and the membrane's own material points.
#include "sim/run/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace ghostflow::sim;

namespace {

Scene oblate(LawType law, double G, double tilt_deg, ReferenceRadius radius, double end) {
  Scene sc;
  sc.name = "oblate";
  sc.capsule().shape = ShapeSpec{ShapeType::spheroid, 0.5, tilt_deg, radius};
  sc.capsule().mesh.n = 18;
  sc.capsule().membrane.law = law;
  sc.capsule().membrane.G = G;
  sc.capsule().membrane.beta = 10;
  sc.domain = DomainSpec{4.0, 32};
  sc.numerics.integrator = Integrator::rk2;
  sc.numerics.threads = 2;
  sc.numerics.planning = FftPlanning::estimate;
  sc.time.dt_auto = true;
  sc.time.end = end;
  sc.outputs.every = 0.05;
  sc.outputs.series = {Observable::taylor, Observable::inclination, Observable::membrane_phase};
  sc.outputs.tank_treading = true;
  return sc;
}

MotionSummary run_motion(const Scene& sc, RunSummary& r) {
  MemorySink sink;
  r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  REQUIRE(r.motion);
  const MotionSummary& m = *r.motion;
  std::cout << "  G " << sc.capsule().membrane.G << ": " << m.regime << ", flips " << m.flips << ", flip period "
            << m.flip_period.value_or(0) << ", membrane period " << m.membrane_period.value_or(0)
            << ", membrane turned " << m.membrane_rotation_deg.value_or(0) << " deg, shape " << m.rotation_deg
            << " deg, volume change " << m.volume_change.value_or(0) << " (dt " << r.time_step.dt << ", "
            << r.wall_s << " s)\n";
  return m;
}

}  // namespace

TEST_CASE("the rigid limit: a stiff 2:1 oblate capsule flips with Jeffery's half period 7.85", "[long][validation][motion]") {
  // Jeffery (1922): a spheroid of axis ratio r turns with period 2 pi (r + 1/r) / gamma_dot in an
  // unbounded fluid, half a turn between flips. At G = 0.001 the capsule deforms by ~1 % in D.
  const double half_period = std::numbers::pi * (2.0 + 0.5);
  RunSummary r;
  const MotionSummary m = run_motion(oblate(LawType::neo_hookean, 0.001, 0, ReferenceRadius::equal_volume, 25), r);
  CHECK(m.regime == "tumbling");
  CHECK(m.flips >= 3);
  REQUIRE(m.flip_period);
  // The periodic box (4a, images 4a apart) and the grid: measured +-1 % at box 4a and 8a (docs/results.md).
  CHECK(std::abs(*m.flip_period - half_period) / half_period < 0.03);
  // A rigid body's material turns with it: membrane and shape rotate alike.
  REQUIRE(m.membrane_rotation_deg);
  CHECK(*m.membrane_rotation_deg / m.rotation_deg == Approx(1.0).epsilon(0.1));
}

TEST_CASE("the paper's oblate ghost tumbles at G = 0.03: its membrane turns once per two flips",
          "[long][validation][motion]") {
  RunSummary r;
  const MotionSummary m = run_motion(oblate(LawType::evans_skalak, 0.03, 45, ReferenceRadius::equal_area, 30), r);
  CHECK(m.regime == "tumbling");
  REQUIRE(m.flip_period);
  REQUIRE(m.membrane_period);
  CHECK(*m.membrane_period / *m.flip_period == Approx(2.0).epsilon(0.05));
  CHECK_FALSE(r.tank_treading);
}

TEST_CASE("at G = 0.3 the oblate ghost swings: a bounded inclination, a membrane turning through it at about the "
          "period eqs 35-37 estimate", "[long][validation][motion]") {
  RunSummary r;
  const MotionSummary m = run_motion(oblate(LawType::evans_skalak, 0.3, 45, ReferenceRadius::equal_area, 30), r);
  CHECK(m.regime == "swinging");
  CHECK(m.flips == 0);
  CHECK(m.late_max_deg - m.late_min_deg < 20);
  CHECK(m.late_min_deg > 0);
  REQUIRE(m.membrane_period);
  REQUIRE(r.tank_treading);
  CHECK(*m.membrane_period == Approx(r.tank_treading->period).epsilon(0.05));
}
