// Tank-treading period (eqs 35-37) on prescribed membrane motions with known periods.
#include <catch2/catch.hpp>

#include "sim/membrane/mesh.hpp"
#include "sim/diagnostics/tank_treading.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

using namespace ghostflow::sim;

namespace {

constexpr double kPi = std::numbers::pi;

// Rotates about z by angle, then stretches by (sx, sy, 1): material points of a unit sphere driven
// along fixed ellipses (tank treading of an ellipsoid; rigid rotation when sx = sy = 1).
Positions treaded(const Positions& sphere, double angle, double sx, double sy) {
  Positions out;
  const double c = std::cos(angle), s = std::sin(angle);
  for (const Vec3& p : sphere) out.emplace_back(sx * (c * p.x() - s * p.y()), sy * (s * p.x() + c * p.y()), p.z());
  return out;
}

}  // namespace

TEST_CASE("rigid rotation of a sphere at omega=-0.5 gives the period 4 pi within 1%", "[tank]") {
  // n = 36 is even: a node ring lies exactly on the centroid plane.
  const TriMesh m = make_cubed_sphere(36, 1.0);
  const double omega = -0.5, dt = 0.01;
  const Positions x1 = treaded(m.nodes, 0.3, 1, 1), x2 = treaded(m.nodes, 0.3 + omega * dt, 1, 1);
  const auto tt = tank_treading_period(x1, x2, m.tris, dt);
  REQUIRE(tt);
  std::cout << "[measured] rigid sphere: period " << tt->period << " (4 pi = " << 4 * kPi << "), " << tt->elements
            << " elements\n";
  CHECK(std::abs(tt->period / (4 * kPi) - 1) < 0.01);
  CHECK(tt->elements >= 4 * 36);
}

TEST_CASE("ellipsoid tank treading (material moving along a fixed ellipse) gives the period 2 pi/|omega| within 1%", "[tank]") {
  const TriMesh m = make_cubed_sphere(36, 1.0);
  for (double omega : {-0.5, 0.4}) {
    const double dt = 0.02;
    const Positions x1 = treaded(m.nodes, 1.0, 1.2, 0.8), x2 = treaded(m.nodes, 1.0 + omega * dt, 1.2, 0.8);
    const auto tt = tank_treading_period(x1, x2, m.tris, dt);
    REQUIRE(tt);
    const double expect = 2 * kPi / std::abs(omega);
    std::cout << "[measured] ellipsoid tank treading omega=" << omega << ": period " << tt->period << " (expect "
              << expect << ", rel err " << tt->period / expect - 1 << "), " << tt->elements << " elements\n";
    INFO("omega " << omega);
    CHECK(std::abs(tt->period / expect - 1) < 0.01);
  }
}

TEST_CASE("tank-treading period does not depend on the starting phase (round-off in the centroid height)", "[tank]") {
  // The centroid height of the n = 36 ellipsoid is ~1e-15 with a sign that changes with the phase;
  // the node ring at z = 0 must not fall on different sides of the plane in the two configurations.
  const TriMesh m = make_cubed_sphere(36, 1.0);
  const double omega = -0.5, dt = 0.01;
  int ok = 0, phases = 0;
  double worst = 0;
  for (int k = 0; k < 100; ++k, ++phases) {
    const double a = 0.0317 * k;
    const auto tt = tank_treading_period(treaded(m.nodes, a, 1.2, 0.8), treaded(m.nodes, a + omega * dt, 1.2, 0.8),
                                         m.tris, dt);
    if (!tt) continue;
    worst = std::max(worst, std::abs(tt->period / (4 * kPi) - 1));
    ++ok;
  }
  std::cout << "[measured] " << ok << "/" << phases << " phases gave a period, worst rel err " << worst << "\n";
  CHECK(ok == phases);
  CHECK(worst < 0.01);
}

TEST_CASE("tank-treading period survives round-off noise on a node ring lying in the plane", "[tank]") {
  // In a symmetric shear run the n = 36 equator ring stays on the centroid plane only to round-off; the
  // cut elements then differ from step to step, and cut-segment midpoints jump by a fraction of an
  // element. The period must come out right anyway.
  const TriMesh m = make_cubed_sphere(36, 1.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-1e-13, 1e-13);
  const double omega = -0.5, dt = 1e-3;
  Positions x1 = treaded(m.nodes, 0.2, 1.2, 0.8), x2 = treaded(m.nodes, 0.2 + omega * dt, 1.2, 0.8);
  for (std::size_t i = 0; i < x1.size(); ++i) {
    if (std::abs(x1[i].z()) < 1e-12) x1[i].z() += noise(rng);
    if (std::abs(x2[i].z()) < 1e-12) x2[i].z() += noise(rng);
  }
  const auto tt = tank_treading_period(x1, x2, m.tris, dt);
  REQUIRE(tt);
  std::cout << "[measured] noisy ring: period " << tt->period << " (expect " << 4 * kPi << "), " << tt->elements
            << " elements\n";
  CHECK(std::abs(tt->period / (4 * kPi) - 1) < 0.01);
}

TEST_CASE("tank treading is not reported for a straining motion whose angular velocities change sign", "[tank]") {
  const TriMesh m = make_cubed_sphere(12, 1.0);
  Positions x2 = m.nodes;
  for (Vec3& p : x2) p = Vec3(1.01 * p.x(), p.y() / 1.01, p.z());
  const auto tt = tank_treading_period(m.nodes, x2, m.tris, 0.01);
  std::cout << "[measured] straining motion: " << (tt ? "period reported" : "no period") << "\n";
  CHECK_FALSE(tt);
}

TEST_CASE("tank treading needs at least 8 elements crossing the plane", "[tank]") {
  // Octahedron: the plane z = 0 through its 4 equatorial nodes cuts only the 4 lower faces.
  TriMesh m;
  m.nodes = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  for (int k = 0; k < 4; ++k) {
    m.tris.push_back({k, (k + 1) % 4, 4});
    m.tris.push_back({(k + 1) % 4, k, 5});
  }
  const Positions x2 = treaded(m.nodes, -0.01, 1, 1);
  CHECK_FALSE(tank_treading_period(m.nodes, x2, m.tris, 0.02));
  // The same motion on a real mesh does give a period.
  const TriMesh s = make_cubed_sphere(4, 1.0);
  const auto tt = tank_treading_period(s.nodes, treaded(s.nodes, -0.01, 1, 1), s.tris, 0.02);
  REQUIRE(tt);
  std::cout << "[measured] n=4 sphere: " << tt->elements << " elements, period " << tt->period << " (expect "
            << 4 * kPi << ")\n";
  CHECK(tt->period == Approx(4 * kPi).epsilon(0.01));
}
