#include "sim/diagnostics/stability_watch.hpp"

#include "sim/membrane/mesh.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace ghostflow::sim;

namespace {
std::vector<double> unit_ratios(const TriMesh& m) { return std::vector<double>(m.tris.size(), 1.0); }
}  // namespace

TEST_CASE("a calm membrane raises no alarm", "[stability]") {
  const TriMesh m = make_cubed_sphere(4, 1.0);
  StabilityWatch w(m.nodes, m.tris);
  std::vector<Vec3> u(m.nodes.size(), Vec3(1, 0, 0));
  for (long s = 1; s <= 20; ++s) {
    CHECK_FALSE(w.check_velocity(u));
    CHECK_FALSE(w.check_positions(m.nodes, unit_ratios(m), s));
  }
}

TEST_CASE("non-finite velocities and positions are caught", "[stability]") {
  const TriMesh m = make_cubed_sphere(4, 1.0);
  StabilityWatch w(m.nodes, m.tris);
  std::vector<Vec3> u(m.nodes.size(), Vec3(0, 1, 0));
  u[7].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(w.check_velocity(u));
  Positions x = m.nodes;
  x[3].z() = std::numeric_limits<double>::infinity();
  CHECK(w.check_positions(x, unit_ratios(m), 1));
}

TEST_CASE("a bounded every-other-step oscillation is caught after a few steps", "[stability]") {
  const TriMesh m = make_cubed_sphere(4, 1.0);
  StabilityWatch w(m.nodes, m.tris);
  std::vector<Vec3> up(m.nodes.size(), Vec3(0, 0.3, 0)), down(m.nodes.size(), Vec3(0, -0.3, 0));
  int first_alarm = -1;
  for (int s = 0; s < 20 && first_alarm < 0; ++s)
    if (auto a = w.check_velocity(s % 2 ? down : up)) {
      first_alarm = s;
      CHECK(a->reason.find("saw-tooth") != std::string::npos);
    }
  CHECK(first_alarm == StabilityWatch::kSawtoothSteps);
}

TEST_CASE("an inverted element, a degenerate element and runaway geometry are caught", "[stability]") {
  const TriMesh m = make_cubed_sphere(4, 1.0);
  {
    StabilityWatch w(m.nodes, m.tris);
    Positions x = m.nodes;
    // Reflect one node across the opposite edge of its triangle: that element folds over.
    const Triangle& t = m.tris[0];
    x[t[0]] = x[t[1]] + x[t[2]] - x[t[0]];
    const auto a = w.check_positions(x, unit_ratios(m), 1);
    REQUIRE(a);
    CHECK(a->worst_element >= 0);
  }
  {
    StabilityWatch w(m.nodes, m.tris);
    auto J = unit_ratios(m);
    J[5] = 0.001;
    const auto a = w.check_positions(m.nodes, J, 1);
    REQUIRE(a);
    CHECK(a->worst_element == 5);
    CHECK_FALSE(a->volume_leak);
  }
  {
    StabilityWatch w(m.nodes, m.tris);
    Positions x = m.nodes;
    for (auto& p : x) p *= 1.1;  // volume +33 %
    const auto a = w.check_positions(x, unit_ratios(m), 10);
    REQUIRE(a);
    CHECK(a->volume_leak);  // told apart from a failing membrane: the advice differs
  }
  {
    StabilityWatch w(m.nodes, m.tris);
    Positions x = m.nodes;
    for (auto& p : x) p += Vec3(2e6, 0, 0);  // finite, but far beyond any physical excursion
    const auto a = w.check_positions(x, unit_ratios(m), 1);
    REQUIRE(a);
    CHECK(a->reason.find("runaway node position") != std::string::npos);
  }
}
