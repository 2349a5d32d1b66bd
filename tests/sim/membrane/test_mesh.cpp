// Mesh generators: topology, orientation, accuracy of the sphere, spheroid and discoid shapes.
#include <catch2/catch.hpp>

#include "sim/membrane/geometry.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/diagnostics/vtk_writer.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

using namespace ghostflow::sim;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double C0 = 0.207161, C1 = 2.002558, C2 = -1.122762;  // Evans & Fung, docs/method.md#physics-notes

// Directed-edge multiplicities: on a closed, consistently oriented surface every directed edge
// appears once and its reverse once.
std::map<std::pair<int, int>, int> directed_edges(const TriMesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (const Triangle& t : m.tris)
    for (int k = 0; k < 3; ++k) ++count[{t[k], t[(k + 1) % 3]}];
  return count;
}

int bad_edges(const TriMesh& m) {
  const auto count = directed_edges(m);
  int bad = 0;
  for (const auto& [e, c] : count) {
    auto rev = count.find({e.second, e.first});
    if (c != 1 || rev == count.end() || rev->second != 1) ++bad;
  }
  return bad;
}

long euler_characteristic(const TriMesh& m) {
  std::set<std::pair<int, int>> edges;
  for (const Triangle& t : m.tris)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return static_cast<long>(m.nodes.size()) - static_cast<long>(edges.size()) + static_cast<long>(m.tris.size());
}

// Distance along +y from the plane y = 0 to the surface above (x, z): the discoid's half-thickness.
// Ray-cast against the triangles, so it measures the mesh, not the formula.
std::optional<double> height_above(const TriMesh& m, double x, double z) {
  for (const Triangle& t : m.tris) {
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
    if (a.y() < 0 && b.y() < 0 && c.y() < 0) continue;
    // Barycentric coordinates of (x, z) in the triangle projected on the x-z plane.
    const double d = (b.x() - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (b.z() - a.z());
    if (d == 0) continue;
    const double u = ((x - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (z - a.z())) / d;
    const double v = ((b.x() - a.x()) * (z - a.z()) - (x - a.x()) * (b.z() - a.z())) / d;
    if (u < -1e-12 || v < -1e-12 || u + v > 1 + 1e-12) continue;
    const double y = a.y() + u * (b.y() - a.y()) + v * (c.y() - a.y());
    if (y > 0) return y;
  }
  return std::nullopt;
}

// Evans & Fung full thickness over rim radius at rho (eq 38).
double ef_thickness(double rho) {
  const double r2 = rho * rho;
  return std::sqrt(1 - r2) * (C0 + C1 * r2 + C2 * r2 * r2);
}

// Composite Simpson rule on [a, b] with 2m intervals.
template <class F>
double simpson(F f, double a, double b, int m = 2000) {
  const double h = (b - a) / (2 * m);
  double s = f(a) + f(b);
  for (int i = 1; i < 2 * m; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

}  // namespace

TEST_CASE("cubed sphere has 6n^2+2 nodes and 12n^2 triangles (n=36: 7778 / 15552)", "[mesh]") {
  for (int n : {1, 4, 36}) {
    const TriMesh m = make_cubed_sphere(n, 1.0);
    std::cout << "[measured] cubed sphere n=" << n << ": " << m.nodes.size() << " nodes, " << m.tris.size()
              << " triangles\n";
    CHECK(m.nodes.size() == static_cast<std::size_t>(6 * n * n + 2));
    CHECK(m.tris.size() == static_cast<std::size_t>(12 * n * n));
  }
  const TriMesh m36 = make_cubed_sphere(36, 1.0);
  CHECK(m36.nodes.size() == 7778);
  CHECK(m36.tris.size() == 15552);
}

TEST_CASE("cubed sphere nodes lie on the sphere of the given radius", "[mesh]") {
  const TriMesh m = make_cubed_sphere(12, 2.5);
  double worst = 0;
  for (const Vec3& p : m.nodes) worst = std::max(worst, std::abs(p.norm() - 2.5));
  std::cout << "[measured] max | |x| - r | = " << worst << "\n";
  CHECK(worst < 1e-13);
}

TEST_CASE("generated meshes are closed surfaces: Euler characteristic V - E + F = 2", "[mesh]") {
  const std::vector<std::pair<const char*, TriMesh>> meshes = {
      {"sphere n=4", make_cubed_sphere(4, 1.0)},
      {"sphere n=36", make_cubed_sphere(36, 1.0)},
      {"spheroid n=9", make_spheroid(9, 1.0, 0.5, 45.0)},
      {"biconcave n=10", make_biconcave(10, 1.0, 20.0)}};
  for (const auto& [name, m] : meshes) {
    const long chi = euler_characteristic(m);
    std::cout << "[measured] " << name << ": V - E + F = " << chi << "\n";
    INFO(name);
    CHECK(chi == 2);
  }
}

TEST_CASE("every edge is shared by exactly two triangles with opposite orientation", "[mesh]") {
  for (int n : {1, 4, 7, 36}) {
    const TriMesh m = make_cubed_sphere(n, 1.0);
    const int bad = bad_edges(m);
    std::cout << "[measured] sphere n=" << n << ": " << bad << " edges not shared once each way\n";
    INFO("n = " << n);
    CHECK(bad == 0);
  }
  CHECK(bad_edges(make_spheroid(6, 1.0, 0.5, 30.0)) == 0);
  CHECK(bad_edges(make_biconcave(6, 3.91, 0.0)) == 0);
}

TEST_CASE("generated meshes are oriented outward: positive volume, sphere normals point away from the centre", "[mesh]") {
  const TriMesh m = make_cubed_sphere(8, 1.0);
  const double V = enclosed_volume(m.nodes, m.tris);
  std::cout << "[measured] sphere n=8 signed volume " << V << "\n";
  CHECK(V > 0);
  int inward = 0;
  for (const Triangle& t : m.tris) {
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
    if ((b - a).cross(c - a).dot(a + b + c) <= 0) ++inward;
  }
  CHECK(inward == 0);
  // Consistent orientation (previous test) plus positive volume means every triangle is outward.
  const TriMesh s = make_spheroid(8, 1.0, 0.5, 45.0);
  CHECK(enclosed_volume(s.nodes, s.tris) > 0);
  const TriMesh d = make_biconcave(8, 1.0, 10.0);
  CHECK(enclosed_volume(d.nodes, d.tris) > 0);
}

TEST_CASE("orient_outward flips an inverted mesh and leaves an outward one alone", "[mesh]") {
  TriMesh m = make_cubed_sphere(4, 1.0);
  const auto original = m.tris;
  orient_outward(m);
  CHECK(m.tris == original);
  for (Triangle& t : m.tris) std::swap(t[0], t[1]);
  CHECK(enclosed_volume(m.nodes, m.tris) < 0);
  orient_outward(m);
  const double V = enclosed_volume(m.nodes, m.tris);
  std::cout << "[measured] volume after orient_outward " << V << "\n";
  CHECK(V > 0);
  CHECK(bad_edges(m) == 0);
}

TEST_CASE("paper sphere mesh n=36: area within 0.1% of 4pi, volume within 0.2% of 4pi/3", "[mesh]") {
  const TriMesh m = make_cubed_sphere(36, 1.0);
  const double A = surface_area(m.nodes, m.tris), V = enclosed_volume(m.nodes, m.tris);
  const double eA = A / (4 * kPi) - 1, eV = V / (4 * kPi / 3) - 1;
  std::cout << "[measured] n=36 area rel err " << eA << ", volume rel err " << eV << "\n";
  CHECK(std::abs(eA) < 1e-3);
  CHECK(std::abs(eV) < 2e-3);
}

TEST_CASE("mesh quality of the paper sphere mesh: element area ratio min/max", "[mesh]") {
  const TriMesh m = make_cubed_sphere(36, 1.0);
  const MeshQuality q = mesh_quality(m);
  std::cout << "[measured] n=36 area min/max = " << q.area_min << "/" << q.area_max << " ratio " << q.area_ratio
            << ", edge min/max = " << q.edge_min << "/" << q.edge_max << "\n";
  CHECK(q.area_ratio > 0.5);  // equiangular mapping keeps elements within a factor of 2
  CHECK(q.area_ratio <= 1.0);
  CHECK(q.area_min == Approx(q.area_ratio * q.area_max));
  // Grid spacing is about (pi/2)/n; the longest edges are quad diagonals, sqrt(2) times that.
  const double spacing = kPi / (2 * 36);
  CHECK(q.edge_min > 0.5 * spacing);
  CHECK(q.edge_max < 1.5 * spacing);
}

TEST_CASE("translate shifts every node and keeps the shape", "[mesh]") {
  TriMesh m = make_cubed_sphere(4, 1.0);
  const TriMesh before = m;
  translate(m, Vec3(1.5, -2, 3));
  double worst = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    worst = std::max(worst, (m.nodes[i] - before.nodes[i] - Vec3(1.5, -2, 3)).norm());
  CHECK(worst < 1e-15);
  CHECK(enclosed_volume(m.nodes, m.tris) == Approx(enclosed_volume(before.nodes, before.tris)).epsilon(1e-12));
}

TEST_CASE("spheroid volume equals 4/3 pi r^3 aspect and its short axis is tilted by tilt_deg", "[mesh]") {
  const double aspect = 0.5, r = 1.3;
  const TriMesh s = make_spheroid(36, r, aspect, 0.0);
  const TriMesh ball = make_cubed_sphere(36, r);
  const double V = enclosed_volume(s.nodes, s.tris);
  // The linear map scales each tetrahedron by exactly `aspect`.
  CHECK(V == Approx(aspect * enclosed_volume(ball.nodes, ball.tris)).epsilon(1e-12));
  const double eV = V / (4 * kPi / 3 * r * r * r * aspect) - 1;
  std::cout << "[measured] spheroid 2:1 n=36 volume rel err vs analytic " << eV << "\n";
  CHECK(std::abs(eV) < 2e-3);

  const double tilt = 45.0, t = tilt * kPi / 180;
  const TriMesh st = make_spheroid(12, r, aspect, tilt);
  const Vec3 short_dir(-std::sin(t), std::cos(t), 0), long_dir(std::cos(t), std::sin(t), 0);
  double ext_short = 0, ext_long = 0;
  for (const Vec3& p : st.nodes) {
    ext_short = std::max(ext_short, std::abs(p.dot(short_dir)));
    ext_long = std::max(ext_long, std::abs(p.dot(long_dir)));
  }
  std::cout << "[measured] tilted spheroid extents: short " << ext_short << ", long " << ext_long << "\n";
  CHECK(ext_short == Approx(r * aspect).epsilon(1e-12));
  CHECK(ext_long == Approx(r).epsilon(1e-12));
}

TEST_CASE("spheroid equal-volume and equal-area radii match the analytic volume and a quadrature of the area", "[mesh]") {
  for (double aspect : {1.0, 0.999999, 0.5, 0.2, 1.5}) {
    const double rv = spheroid_equal_volume_radius(aspect), ra = spheroid_equal_area_radius(aspect);
    // Surface of revolution about the symmetry axis: radius sin(th), height aspect*cos(th).
    const double area = 2 * kPi * simpson([&](double th) {
      return std::sin(th) * std::hypot(std::cos(th), aspect * std::sin(th));
    }, 0.0, kPi);
    std::cout << "[measured] aspect " << aspect << ": r_vol " << rv << ", r_area " << ra << " (quadrature "
              << std::sqrt(area / (4 * kPi)) << ")\n";
    INFO("aspect " << aspect);
    CHECK(4 * kPi / 3 * rv * rv * rv == Approx(4 * kPi / 3 * aspect).epsilon(1e-13));
    CHECK(ra == Approx(std::sqrt(area / (4 * kPi))).epsilon(1e-9));
  }
  // And the meshes agree: the 2:1 spheroid's area on n=36.
  const TriMesh s = make_spheroid(36, 1.0, 0.5, 0.0);
  const double ra = spheroid_equal_area_radius(0.5);
  const double eA = surface_area(s.nodes, s.tris) / (4 * kPi * ra * ra) - 1;
  std::cout << "[measured] 2:1 spheroid n=36 area rel err vs equal-area sphere " << eA << "\n";
  CHECK(std::abs(eA) < 1e-3);
}

TEST_CASE("biconcave discoid: centre thickness 0.207, max ~2.6/3.91 rim radii, dimpled at the centre", "[mesh]") {
  const double R = 3.91;
  const TriMesh m = make_biconcave(36, R, 0.0);
  const auto h0 = height_above(m, 0.0, 0.0), h05 = height_above(m, 0.5 * R, 0.0);
  REQUIRE(h0);
  REQUIRE(h05);
  const double t0 = 2 * *h0 / R, t05 = 2 * *h05 / R;
  std::cout << "[measured] discoid thickness/rim: centre " << t0 << ", rho=0.5 " << t05 << "\n";
  CHECK(t0 == Approx(C0).epsilon(1e-3));
  CHECK(t0 < t05);  // concave at the centre (with C2 > 0 it is not)

  // Thickest ring, from ray casts along a radius, against the formula's maximum.
  double tmax = 0, rho_max = 0, fmax = 0, rho_fmax = 0;
  for (int i = 0; i < 100; ++i) {
    const double rho = 0.01 * i;
    const auto h = height_above(m, rho * R, 0.0);
    if (h && 2 * *h / R > tmax) tmax = 2 * *h / R, rho_max = rho;
    if (ef_thickness(rho) > fmax) fmax = ef_thickness(rho), rho_fmax = rho;
  }
  std::cout << "[measured] discoid max thickness/rim " << tmax << " at rho " << rho_max << " (formula " << fmax
            << " at rho " << rho_fmax << "; x 3.91 um = " << tmax * R << " um)\n";
  CHECK(tmax == Approx(fmax).epsilon(5e-3));
  CHECK(tmax == Approx(2.6 / 3.91).epsilon(0.03));
  double rim = 0;
  for (const Vec3& p : m.nodes) rim = std::max(rim, std::hypot(p.x(), p.z()));
  CHECK(rim == Approx(R).epsilon(1e-12));
}

TEST_CASE("biconcave unit-rim area matches a quadrature of the Evans-Fung surface of revolution", "[mesh]") {
  // Parametrised as the mapped sphere: radius sin(th), height cos(th) g(sin^2 th), g = 0.5 poly.
  auto g = [](double r2) { return 0.5 * (C0 + C1 * r2 + C2 * r2 * r2); };
  auto dg = [](double r2) { return 0.5 * (C1 + 2 * C2 * r2); };
  const double half = 2 * kPi * simpson([&](double th) {
    const double s = std::sin(th), c = std::cos(th);
    const double dr = c, dh = -s * g(s * s) + c * dg(s * s) * 2 * s * c;
    return s * std::hypot(dr, dh);
  }, 0.0, kPi / 2);
  const double A = biconcave_unit_rim_area();
  std::cout << "[measured] biconcave unit-rim area " << A << " (quadrature " << 2 * half
            << "); rim radius for 140 um^2: " << std::sqrt(140.0 / A) << " um\n";
  CHECK(A == Approx(2 * half).epsilon(5e-4));
  CHECK(biconcave_unit_rim_area() == A);  // cached, same value
}

TEST_CASE("membrane VTK snapshot has every node, triangle and area ratio, at full precision", "[mesh]") {
  const TriMesh m = make_cubed_sphere(2, 1.0);
  std::vector<double> ratio(m.tris.size(), 1.0);
  ratio[3] = 1.0 / 3.0;
  const std::string vtk = membrane_vtk(m.nodes, m.tris, ratio, "capsule\nt=0");
  std::istringstream in(vtk);
  std::string line;
  std::getline(in, line);
  CHECK(line == "# vtk DataFile Version 3.0");
  std::getline(in, line);
  CHECK(line == "capsule t=0");
  std::string word;
  in >> word >> word >> word;  // ASCII DATASET POLYDATA
  CHECK(word == "POLYDATA");
  std::size_t np = 0, nt = 0, nint = 0;
  in >> word >> np >> word;
  CHECK(np == m.nodes.size());
  double worst = 0;
  for (std::size_t i = 0; i < np; ++i) {
    Vec3 p;
    in >> p.x() >> p.y() >> p.z();
    worst = std::max(worst, (p - m.nodes[i]).cwiseAbs().maxCoeff());
  }
  CHECK(worst == 0.0);  // round-trips bitwise
  in >> word >> nt >> nint;
  CHECK(word == "POLYGONS");
  CHECK(nt == m.tris.size());
  CHECK(nint == 4 * nt);
  for (std::size_t e = 0; e < nt; ++e) {
    int three;
    Triangle t;
    in >> three >> t[0] >> t[1] >> t[2];
    CHECK((three == 3 && t == m.tris[e]));
  }
  std::size_t ncell = 0;
  in >> word >> ncell;
  CHECK(word == "CELL_DATA");
  CHECK(ncell == nt);
  in >> word >> word >> word >> word >> word >> word;  // SCALARS area_ratio double 1 LOOKUP_TABLE default
  CHECK(word == "default");
  std::vector<double> back(nt);
  for (double& v : back) in >> v;
  CHECK(back == ratio);
  std::cout << "[measured] VTK snapshot of " << np << " nodes: " << vtk.size() << " bytes\n";
}
