// The membrane phase: markers at the ends of the shear-plane long axis, an unwrapped angle that
// follows the membrane through any number of turns, and a period read from its late half turns.
#include "sim/diagnostics/membrane_phase.hpp"

#include "sim/membrane/mesh.hpp"
#include "sim/diagnostics/orientation_tracker.hpp"
#include "sim/run/simulation.hpp"
#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <numeric>

using namespace ghostflow::sim;

namespace {

constexpr double pi = std::numbers::pi;

std::vector<int> all_nodes(const TriMesh& m) {
  std::vector<int> n(m.nodes.size());
  std::iota(n.begin(), n.end(), 0);
  return n;
}

// Every node turned about z by `angle` (radians, counter-clockwise).
Positions turned(const Positions& x0, double angle) {
  Positions x = x0;
  const double c = std::cos(angle), s = std::sin(angle);
  for (auto& p : x) p = Vec3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
  return x;
}

}  // namespace

TEST_CASE("the markers start at the ends of the shear-plane section's long axis", "[membrane_phase]") {
  const TriMesh m = make_spheroid(12, 1.0, 0.5, 30);
  MembranePhase phase(m.nodes, all_nodes(m), 0.0);
  const Vec3 a = m.nodes[phase.marker_a()], b = m.nodes[phase.marker_b()];
  CHECK(std::abs(a.z()) < 0.05);
  CHECK(std::abs(b.z()) < 0.05);
  CHECK((a - b).norm() == Approx(2.0).epsilon(0.02));  // the long axis of a unit-long-axis spheroid
  const double angle = std::atan2((a - b).y(), (a - b).x()) * 180 / pi;
  CHECK(std::remainder(angle - 30, 180.0) == Approx(0).margin(3));
}

TEST_CASE("the phase unwraps through several turns and a uniform rotation's period is 2 pi / omega",
          "[membrane_phase]") {
  const TriMesh m = make_spheroid(12, 1.0, 0.5, 0);
  MembranePhase phase(m.nodes, all_nodes(m), 0.0);
  const double omega = 0.5;  // a sphere's membrane in shear turns at gamma_dot / 2, clockwise
  for (int i = 0; i <= 400; ++i) phase.add(0.1 * i, turned(m.nodes, -omega * 0.1 * i));
  const MembranePhaseSummary s = phase.summary();
  CHECK(s.rotation_deg == Approx(-omega * 40 * 180 / pi).epsilon(1e-9));  // -1146 degrees, past 3 turns
  CHECK(s.half_turns == 6);
  REQUIRE(s.period);
  CHECK(*s.period == Approx(2 * pi / omega).epsilon(1e-3));
}

TEST_CASE("a membrane turning at a varying rate has the period of the whole turn", "[membrane_phase]") {
  // A material point of a tank-treading ellipse: d psi/dt = -omega (1 + e cos 2 psi), whose exact
  // period is 2 pi / (omega sqrt(1 - e^2)); the rate varies by a factor 3 within each turn.
  const TriMesh m = make_spheroid(12, 1.0, 0.5, 0);
  MembranePhase phase(m.nodes, all_nodes(m), 0.0);
  const double omega = 0.5, e = 0.5, dt = 0.01;
  double psi = 0;
  for (int i = 0; i <= 6000; ++i) {
    if (i % 10 == 0) phase.add(dt * i, turned(m.nodes, psi));
    // RK4 on the phase ODE.
    const auto f = [&](double p) { return -omega * (1 + e * std::cos(2 * p)); };
    const double k1 = f(psi), k2 = f(psi + 0.5 * dt * k1), k3 = f(psi + 0.5 * dt * k2), k4 = f(psi + dt * k3);
    psi += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const MembranePhaseSummary s = phase.summary();
  REQUIRE(s.period);
  CHECK(*s.period == Approx(2 * pi / (omega * std::sqrt(1 - e * e))).epsilon(2e-3));
}

TEST_CASE("a run shorter than three half turns has no membrane period, and a settling one is undetermined",
          "[membrane_phase]") {
  const TriMesh m = make_spheroid(12, 1.0, 0.5, 0);
  MembranePhase phase(m.nodes, all_nodes(m), 0.0);
  for (int i = 0; i <= 100; ++i) phase.add(0.1 * i, turned(m.nodes, -0.5 * 0.1 * i));  // 286 degrees
  CHECK(phase.summary().half_turns == 1);
  CHECK_FALSE(phase.summary().period);

  MotionSummary motion;
  motion.regime = "settling";
  motion.membrane_rotation_deg = -100;
  motion.membrane_half_turns = 0;
  classify_motion(motion);
  CHECK(motion.regime == "undetermined");
  motion.regime = "settling";
  motion.membrane_half_turns = 1;
  classify_motion(motion);
  CHECK(motion.regime == "settling");
}

TEST_CASE("a sphere's membrane turns clockwise, no faster than rigid rotation, and the series records it",
          "[membrane_phase]") {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.002, 0.4);
  sc.capsule().mesh.n = 8;
  sc.outputs.series = {Observable::membrane_phase};
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  REQUIRE(sink.samples.size() == 41);
  const double phase_end = sink.samples.back().values.at("membrane_phase_deg");
  const double turned = phase_end - sink.samples.front().values.at("membrane_phase_deg");
  // Rigid rotation with the vorticity would turn the chord by -gamma_dot t / 2 = -11.5 degrees. The
  // markers start on the flow axis (a circle's "long axis" at t = 0 is along x), where the shear
  // flow itself turns a point at -gamma_dot sin^2(theta) = 0, so the membrane turns clockwise but
  // slower: measured -4.4 degrees.
  const double rigid = -0.5 * 0.4 * 180 / pi;
  INFO("membrane phase turned by " << turned);
  CHECK(turned < -1.0);
  CHECK(turned > rigid);
  REQUIRE(r.motion);
  REQUIRE(r.motion->membrane_rotation_deg);
  CHECK(*r.motion->membrane_rotation_deg == Approx(phase_end - sink.samples.front().values.at("membrane_phase_deg")));
  CHECK(r.motion->grid == 16);
  REQUIRE(r.motion->volume_change);
  CHECK(std::abs(*r.motion->volume_change) < 0.01);
  // Too short to say: D still grows (not steady) and the membrane has not turned a half turn.
  CHECK(r.motion->regime == "undetermined");
}

TEST_CASE("a sphere too stiff to leave its round section still has a motion block: undetermined, with the "
          "membrane's turn", "[membrane_phase]") {
  // Neo-Hookean G = 1e-4: steady D = 25 G / 4 = 6e-4, below the tracker's 1e-3, so the section
  // never has a long axis to follow.
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 1e-4, 16, 0.002, 0.2);
  sc.capsule().mesh.n = 8;
  sc.time.dt_auto = true;
  sc.outputs.series = {Observable::taylor, Observable::membrane_phase};
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  CHECK(sink.samples.back().values.at("taylor_D") < OrientationTracker::min_defined_D);
  REQUIRE(r.motion);
  CHECK(r.motion->round_section);
  CHECK(r.motion->regime == "undetermined");
  CHECK(r.motion->flips == 0);
  REQUIRE(r.motion->membrane_rotation_deg);
  CHECK(*r.motion->membrane_rotation_deg < 0);  // clockwise with the vorticity
}
