// Global measures: triangle and surface area, enclosed volume, volume centroid, element areas.
#include <catch2/catch.hpp>

#include "sim/membrane/geometry.hpp"
#include "sim/membrane/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>

using namespace ghostflow::sim;

namespace {

// Unit cube [0,1]^3, 12 outward triangles.
TriMesh unit_cube() {
  TriMesh m;
  for (int i = 0; i < 8; ++i) m.nodes.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Quads counter-clockwise seen from outside, split in two.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.tris.push_back({q[0], q[1], q[2]});
    m.tris.push_back({q[0], q[2], q[3]});
  }
  return m;
}

// Tetrahedron with vertices at the origin and the unit points: volume 1/6, centroid (1/4,1/4,1/4).
TriMesh corner_tetrahedron() {
  TriMesh m;
  m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  m.tris = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

}  // namespace

TEST_CASE("triangle area of a 3-4-5 right triangle is 6", "[geometry]") {
  const double A = triangle_area(Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(0, 4, 0));
  std::cout << "[measured] 3-4-5 triangle area " << A << "\n";
  CHECK(A == Approx(6.0).epsilon(1e-15));
  CHECK(triangle_area(Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(3, 3, 3)) == 0.0);  // degenerate
}

TEST_CASE("unit cube: area 6, volume 1, centroid at its centre", "[geometry]") {
  const TriMesh m = unit_cube();
  const double A = surface_area(m.nodes, m.tris), V = enclosed_volume(m.nodes, m.tris);
  const Vec3 c = volume_centroid(m.nodes, m.tris);
  std::cout << "[measured] cube area " << A << ", volume " << V << ", centroid " << c.transpose() << "\n";
  CHECK(A == Approx(6.0).epsilon(1e-14));
  CHECK(V == Approx(1.0).epsilon(1e-14));
  CHECK((c - Vec3(0.5, 0.5, 0.5)).norm() < 1e-14);
}

TEST_CASE("volume centroid is exact for an asymmetric closed surface (corner tetrahedron)", "[geometry]") {
  const TriMesh m = corner_tetrahedron();
  const double V = enclosed_volume(m.nodes, m.tris);
  const Vec3 c = volume_centroid(m.nodes, m.tris);
  std::cout << "[measured] tetrahedron volume " << V << ", centroid " << c.transpose() << "\n";
  CHECK(V == Approx(1.0 / 6.0).epsilon(1e-14));
  CHECK((c - Vec3(0.25, 0.25, 0.25)).norm() < 1e-15);
}

TEST_CASE("volume and centroid follow a translation far from the origin without losing precision", "[geometry]") {
  TriMesh m = make_cubed_sphere(12, 1.0);
  const double V0 = enclosed_volume(m.nodes, m.tris);
  const Vec3 shift(1e6, -3e5, 2e5);
  translate(m, shift);
  const double V = enclosed_volume(m.nodes, m.tris);
  const Vec3 c = volume_centroid(m.nodes, m.tris);
  std::cout << "[measured] shifted sphere: volume rel change " << V / V0 - 1 << ", centroid error "
            << (c - shift).norm() << "\n";
  CHECK(V == Approx(V0).epsilon(1e-8));
  CHECK((c - shift).norm() < 1e-8);
}

TEST_CASE("volume centroid of an off-centre spheroid is its centre", "[geometry]") {
  TriMesh m = make_spheroid(9, 1.0, 0.5, 30.0);
  translate(m, Vec3(0.3, -0.7, 2.1));
  const Vec3 c = volume_centroid(m.nodes, m.tris);
  std::cout << "[measured] spheroid centroid error " << (c - Vec3(0.3, -0.7, 2.1)).norm() << "\n";
  CHECK((c - Vec3(0.3, -0.7, 2.1)).norm() < 1e-13);
}

TEST_CASE("element areas sum to the surface area", "[geometry]") {
  const TriMesh m = make_biconcave(10, 2.0, 15.0);
  std::vector<double> a{42.0};  // stale content must be replaced
  element_areas(m.nodes, m.tris, a);
  REQUIRE(a.size() == m.tris.size());
  const double sum = std::accumulate(a.begin(), a.end(), 0.0);
  const double A = surface_area(m.nodes, m.tris);
  std::cout << "[measured] sum of element areas " << sum << ", surface area " << A << "\n";
  CHECK(sum == Approx(A).epsilon(1e-13));
  CHECK(*std::min_element(a.begin(), a.end()) > 0);
}
