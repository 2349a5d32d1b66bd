// Shear-plane cross section: half-open cut, Green's-theorem shape, inclination, loops.
#include <catch2/catch.hpp>

#include "sim/diagnostics/cross_section.hpp"
#include "sim/membrane/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

using namespace ghostflow::sim;

namespace {

constexpr double kPi = std::numbers::pi;

// Sphere mapped linearly to semi-axes (ax, ay, az), then rotated about z by deg.
TriMesh ellipsoid(int n, double ax, double ay, double az, double deg) {
  TriMesh m = make_cubed_sphere(n, 1.0);
  const double t = deg * kPi / 180, c = std::cos(t), s = std::sin(t);
  for (Vec3& p : m.nodes) {
    const Vec3 q(ax * p.x(), ay * p.y(), az * p.z());
    p = Vec3(c * q.x() - s * q.y(), s * q.x() + c * q.y(), q.z());
  }
  return m;
}

}  // namespace

TEST_CASE("sphere section at z=0 (n=36): D < 1e-3 and area pi within 0.1%", "[section]") {
  const TriMesh m = make_cubed_sphere(36, 1.0);
  const auto segs = cut_section(m.nodes, m.tris, 0.0);
  const SectionShape s = section_shape(segs);
  std::cout << "[measured] sphere section: " << segs.size() << " segments, area rel err " << s.area / kPi - 1
            << ", D " << s.taylor_D << ", L " << s.length << ", B " << s.breadth << "\n";
  CHECK(s.taylor_D < 1e-3);
  CHECK(std::abs(s.area / kPi - 1) < 1e-3);
  CHECK(s.centroid.norm() < 1e-12);
  CHECK(s.length == Approx(2.0).epsilon(2e-3));
}

TEST_CASE("half-open rule: an equator ring exactly on the plane gives one closed section of the right area", "[section]") {
  // Even n puts a ring of nodes at z = 0 exactly; planes just above and below must agree with it.
  const TriMesh m = make_cubed_sphere(36, 1.0);
  REQUIRE(std::count_if(m.nodes.begin(), m.nodes.end(), [](const Vec3& p) { return p.z() == 0.0; }) == 4 * 36);
  const double A0 = section_shape(cut_section(m.nodes, m.tris, 0.0)).area;
  for (double z : {0.0, 1e-12, -1e-12, 1e-300}) {
    const auto segs = cut_section(m.nodes, m.tris, z);
    const double A = section_shape(segs).area;
    const auto loops = section_loops(m.nodes, m.tris, z);
    std::cout << "[measured] plane z=" << z << ": " << segs.size() << " segments, " << loops.size()
              << " loop(s), area rel err " << A / kPi - 1 << "\n";
    INFO("z = " << z);
    CHECK(A == Approx(A0).epsilon(1e-9));
    CHECK(std::abs(A / kPi - 1) < 1e-3);
    REQUIRE(loops.size() == 1);
    CHECK(loops[0].size() >= 4 * 36);  // the ring of 144 nodes, without doubled points
    // Each segment starts where another one ends: the section is closed.
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const auto& g : segs) sum += g.b - g.a;
    CHECK(sum.norm() < 1e-12);
  }
}

TEST_CASE("ellipsoid (1.2, 0.8, 1): section D = 0.2 within 1e-3, inclination 0", "[section]") {
  const TriMesh m = ellipsoid(36, 1.2, 0.8, 1.0, 0.0);
  const SectionShape s = section_shape(cut_section(m.nodes, m.tris, 0.0));
  std::cout << "[measured] ellipse section D " << s.taylor_D << ", inclination " << s.inclination_deg << " deg, L "
            << s.length << ", B " << s.breadth << "\n";
  CHECK(std::abs(s.taylor_D - 0.2) < 1e-3);
  CHECK(std::abs(s.inclination_deg) < 1e-6);
  CHECK(s.length == Approx(2.4).epsilon(2e-3));
  CHECK(s.breadth == Approx(1.6).epsilon(2e-3));
}

TEST_CASE("ellipsoid rotated 30 deg about z: inclination 30 within 0.2 deg (and -30 the other way)", "[section]") {
  for (double deg : {30.0, -30.0, 89.0, 91.0}) {
    const TriMesh m = ellipsoid(36, 1.2, 0.8, 1.0, deg);
    const SectionShape s = section_shape(cut_section(m.nodes, m.tris, 0.0));
    const double expect = deg > 90 ? deg - 180 : deg;  // reported in (-90, 90]
    std::cout << "[measured] rotated " << deg << " deg: inclination " << s.inclination_deg << ", D " << s.taylor_D
              << "\n";
    INFO("rotation " << deg);
    CHECK(std::abs(s.inclination_deg - expect) < 0.2);
    CHECK(std::abs(s.taylor_D - 0.2) < 1e-3);
  }
}

TEST_CASE("section of an off-centre shape: Green's-theorem centroid and area do not depend on the position", "[section]") {
  TriMesh m = ellipsoid(20, 1.2, 0.8, 1.0, 25.0);
  const SectionShape s0 = section_shape(cut_section(m.nodes, m.tris, 0.3));
  translate(m, Vec3(1e4, -2e4, 5.0));
  const SectionShape s1 = section_shape(cut_section(m.nodes, m.tris, 5.3));
  std::cout << "[measured] shifted section: centroid error " << (s1.centroid - s0.centroid - Eigen::Vector2d(1e4, -2e4)).norm()
            << ", D change " << s1.taylor_D - s0.taylor_D << "\n";
  CHECK((s1.centroid - s0.centroid - Eigen::Vector2d(1e4, -2e4)).norm() < 1e-8);
  CHECK(s1.area == Approx(s0.area).epsilon(1e-7));
  CHECK(s1.taylor_D == Approx(s0.taylor_D).epsilon(1e-6));
}

TEST_CASE("biconcave profile section has the Evans-Fung area pi(C0/2 + C1/8 + C2/16)", "[section]") {
  // The plane z = 0 contains the symmetry axis y: the section is the dumbbell profile of eq 38.
  const TriMesh m = make_biconcave(48, 1.0, 0.0);
  const SectionShape s = section_shape(cut_section(m.nodes, m.tris, 0.0));
  const double expect = kPi * (0.207161 / 2 + 2.002558 / 8 - 1.122762 / 16);
  const auto loops = section_loops(m.nodes, m.tris, 0.0);
  std::cout << "[measured] discoid profile area " << s.area << " (analytic " << expect << "), D " << s.taylor_D
            << ", loops " << loops.size() << "\n";
  CHECK(s.area == Approx(expect).epsilon(2e-3));
  CHECK(loops.size() == 1);
  CHECK(std::abs(s.inclination_deg) < 1e-6);  // disc edge-on along x
}

TEST_CASE("section_loops: one closed loop for a sphere, two for two separate spheres", "[section]") {
  const TriMesh a = make_cubed_sphere(9, 1.0);
  const auto one = section_loops(a.nodes, a.tris, 0.1);
  REQUIRE(one.size() == 1);
  // The loop visits points in order around the circle: signed polygon area is positive (CCW).
  double A = 0;
  for (std::size_t i = 0; i < one[0].size(); ++i) {
    const auto& p = one[0][i];
    const auto& q = one[0][(i + 1) % one[0].size()];
    A += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  const double Ag = section_shape(cut_section(a.nodes, a.tris, 0.1)).area;
  std::cout << "[measured] sphere loop: " << one[0].size() << " points, polygon area " << A << " (Green " << Ag << ")\n";
  CHECK(A == Approx(Ag).epsilon(1e-12));

  TriMesh two = a;
  TriMesh b = make_cubed_sphere(5, 0.5);
  translate(b, Vec3(3, 0, 0));
  const int off = static_cast<int>(two.nodes.size());
  two.nodes.insert(two.nodes.end(), b.nodes.begin(), b.nodes.end());
  for (Triangle t : b.tris) two.tris.push_back({t[0] + off, t[1] + off, t[2] + off});
  const auto loops = section_loops(two.nodes, two.tris, 0.1);
  std::cout << "[measured] two spheres: " << loops.size() << " loops\n";
  CHECK(loops.size() == 2);
}

TEST_CASE("a plane that misses the surface gives no segments and an empty shape", "[section]") {
  const TriMesh m = make_cubed_sphere(6, 1.0);
  const auto segs = cut_section(m.nodes, m.tris, 1.5);
  CHECK(segs.empty());
  CHECK(section_shape(segs).area == 0.0);
  CHECK(section_loops(m.nodes, m.tris, 1.5).empty());
}
