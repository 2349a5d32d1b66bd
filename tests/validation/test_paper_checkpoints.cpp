// Long validation runs (ctest label `long`, tag [long]): the paper's refinement checks and the
// long tank-treading runs that the default suite is too short for. Each prints what it measured.
#include "sim/run/simulation.hpp"
#include "../sim/test_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace ghostflow::sim;

namespace {

Scene base(LawType law, double G, int grid, double dt, double end) {
  Scene sc = ghostflow::test::sphere_scene(law, G, grid, dt, end);
  sc.name = "long";
  sc.numerics.planning = FftPlanning::measure;
  sc.outputs.every = 0.05;
  sc.outputs.add(Observable::area);
  sc.outputs.add(Observable::inclination);
  return sc;
}

Scene oblate_ghost(double beta, Integrator integ) {
  Scene sc = base(LawType::evans_skalak, 0.03, 32, 0.001, 10.0);
  sc.capsule().shape.type = ShapeType::spheroid;
  sc.capsule().shape.aspect = 0.5;
  sc.capsule().shape.tilt_deg = 45;
  sc.capsule().shape.reference_radius = ReferenceRadius::equal_area;
  sc.capsule().membrane.beta = beta;
  sc.numerics.integrator = integ;
  sc.outputs.tank_treading = true;
  return sc;
}

double last(const MemorySink& s, const char* key) { return s.samples.back().values.at(key); }

double max_dev(const MemorySink& s, const char* key) {
  double m = 0;
  for (const auto& x : s.samples) m = std::max(m, std::abs(x.values.at(key) - 1.0));
  return m;
}

}  // namespace

TEST_CASE("halving dt on 64^3 changes the Evans-Skalak sphere's D(0.292) by under 1% (paper: 0.56%)",
          "[long][validation]") {
  MemorySink a, b;
  const RunSummary ra = run_simulation(base(LawType::evans_skalak, 0.01, 64, 0.001, 0.292), a);
  const RunSummary rb = run_simulation(base(LawType::evans_skalak, 0.01, 64, 0.0005, 0.292), b);
  REQUIRE(ra.status == RunSummary::Status::succeeded);
  REQUIRE(rb.status == RunSummary::Status::succeeded);
  const double d = std::abs(last(b, "taylor_D") / last(a, "taylor_D") - 1);
  std::cout << "ES sphere 64^3: D(0.292) dt=0.001 " << last(a, "taylor_D") << ", dt=0.0005 "
            << last(b, "taylor_D") << ", difference " << 100 * d << " % (" << ra.wall_s + rb.wall_s
            << " s)\n";
  CHECK(d < 0.01);
}

TEST_CASE("neo-Hookean sphere G = 0.0125 on 64^3 follows linear theory within 3%", "[long][validation]") {
  Scene sc = base(LawType::neo_hookean, 0.0125, 64, 0.001, 0.5);
  sc.outputs.reference = Reference::linear_theory;
  MemorySink s;
  const RunSummary r = run_simulation(sc, s);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  std::cout << "NH G=0.0125 64^3: final error " << 100 * r.linear_theory->taylor_D_final_rel
            << " %, max " << 100 * r.linear_theory->taylor_D_max_rel << " % (" << r.wall_s << " s)\n";
  CHECK(r.linear_theory->taylor_D_final_rel < 0.03);
  CHECK(max_dev(s, "volume_ratio") < 0.002);
}

TEST_CASE("a 2:1 oblate ghost (beta 60, G 0.03) tumbles at near-constant area, and gets no tank-treading period",
          "[long][validation]") {
  // The paper reports a steady tank-treading ghost here (Table V). With its stress-free oblate
  // reference shape, the membrane resists moving round the rim at this low capillary number and
  // the whole cell turns over instead (shape-memory tumbling; Dupont et al., J. Fluid Mech. 2016,
  // find tumbling for a/b = 0.5, lambda = 1 at low Ca). Our ghost settles towards theta ~ 0 by
  // gd*t ~ 3, as the paper's did, then flips; eqs 35-37 need a steady shape and are not applied.
  MemorySink s;
  const RunSummary r = run_simulation(oblate_ghost(60, Integrator::rk2), s);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  REQUIRE(r.motion);
  std::cout << "oblate ES beta 60 32^3 rk2 to gd*t 10: " << r.motion->regime << ", " << r.motion->flips
            << " flip(s), rotation " << r.motion->rotation_deg << " deg, D(10) " << last(s, "taylor_D")
            << ", inclination " << last(s, "inclination_deg") << " deg, A/A0 " << last(s, "area_ratio") << " ("
            << r.wall_s << " s)\n";
  CHECK(r.motion->regime == "tumbling");
  CHECK(r.motion->flips >= 1);
  CHECK(r.motion->rotation_deg < -135);  // clockwise, as the shear turns it
  CHECK_FALSE(r.tank_treading);
  // The volume is not asserted here: on 32^3 it leaks at first order in h (next test).
  CHECK(std::abs(last(s, "area_ratio") - 1) < 0.01);
}

TEST_CASE("the oblate ghost's volume loss is the IB leak (first order in h), not the time scheme",
          "[long][validation]") {
  // Measured with the 2:1 oblate ghost, beta 60, G 0.03, to gamma_dot t = 2.
  auto loss = [](int grid, Integrator integ) {
    Scene sc = oblate_ghost(60, integ);
    sc.domain.grid = grid;
    sc.time.end = 2.0;
    sc.outputs.tank_treading = false;
    MemorySink s;
    REQUIRE(run_simulation(sc, s).status == RunSummary::Status::succeeded);
    return 1.0 - last(s, "volume_ratio");
  };
  const double e32 = loss(32, Integrator::euler), r32 = loss(32, Integrator::rk2);
  const double e64 = loss(64, Integrator::euler);
  const double euler_inflation = r32 - e32;  // Euler's volume minus RK2's
  const double dt = 0.001, t = 2.0;
  std::cout << "oblate ghost volume loss to gd t = 2: 32^3 Euler " << 100 * e32 << " %, RK2 "
            << 100 * r32 << " %, 64^3 Euler " << 100 * e64 << " %; ratio 32/64 " << e32 / e64
            << "; Euler - RK2 " << 100 * euler_inflation << " % (docs/method.md#physics-notes: ~0.2 dt t = "
            << 100 * 0.2 * dt * t << " %)\n";
  // The spread/interpolated velocity is not discretely divergence-free at the membrane: the leak
  // halves with h.
  CHECK(e32 > 0);
  CHECK(e32 / e64 > 1.6);
  CHECK(e32 / e64 < 2.8);
  // Forward Euler inflates relative to the second-order scheme, by the order docs/method.md#physics-notes gives.
  CHECK(euler_inflation > 0.2 * (0.2 * dt * t));
  CHECK(euler_inflation < 3.0 * (0.2 * dt * t));
}
