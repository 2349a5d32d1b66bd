// Mesh generators: equiangular cubed sphere, and the spheroid and biconcave discoid mapped from it.
#include "sim/membrane/mesh.hpp"

#include "sim/membrane/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace ghostflow::sim {

namespace {

// Rotation about z by tilt_deg (the shapes are tilted in the plane of shear).
void rotate_about_z(TriMesh& m, double tilt_deg) {
  if (tilt_deg == 0.0) return;  // keep coordinates bitwise untouched (exact node rings on planes)
  const double t = tilt_deg * std::numbers::pi / 180.0;
  const double c = std::cos(t), s = std::sin(t);
  for (Vec3& p : m.nodes) p = Vec3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
}

// Coordinate of a cube-surface lattice value c in [-n, n] (step 2) under the equiangular map:
// tan(c * pi / (4n)). The face coordinate |c| = n is set to exactly 1 so that every face computes
// bitwise the same position for a shared node.
double equiangular(int c, int n) {
  if (c == n) return 1.0;
  if (c == -n) return -1.0;
  return std::tan(c * std::numbers::pi / (4.0 * n));
}

}  // namespace

TriMesh make_cubed_sphere(int n, double radius) {
  if (n < 1) throw std::invalid_argument("make_cubed_sphere: n must be >= 1");
  if (!(radius > 0)) throw std::invalid_argument("make_cubed_sphere: radius must be > 0");
  TriMesh m;
  m.nodes.reserve(6 * n * n + 2);
  m.tris.reserve(12 * n * n);
  // Nodes are identified by integer lattice coordinates on the cube surface (each in -n..n, step
  // 2), so nodes on shared face edges and corners deduplicate exactly, with no tolerance.
  const long long span = 2LL * n + 1;
  std::unordered_map<long long, int> index;
  auto node = [&](const std::array<int, 3>& L) {
    const long long key = ((L[0] + n) * span + (L[1] + n)) * span + (L[2] + n);
    auto [it, inserted] = index.try_emplace(key, static_cast<int>(m.nodes.size()));
    if (inserted) {
      const Vec3 p(equiangular(L[0], n), equiangular(L[1], n), equiangular(L[2], n));
      m.nodes.push_back(radius * p / p.norm());
    }
    return it->second;
  };
  std::vector<int> grid((n + 1) * (n + 1));
  for (int d = 0; d < 3; ++d) {
    for (int s : {+1, -1}) {
      // Tangent axes with e_u x e_v = s e_d, so grid quads are counter-clockwise seen from outside.
      int u = (d + 1) % 3, v = (d + 2) % 3;
      if (s < 0) std::swap(u, v);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          std::array<int, 3> L{};
          L[d] = s * n;
          L[u] = 2 * i - n;
          L[v] = 2 * j - n;
          grid[i * (n + 1) + j] = node(L);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int p00 = grid[i * (n + 1) + j], p10 = grid[(i + 1) * (n + 1) + j];
          const int p11 = grid[(i + 1) * (n + 1) + j + 1], p01 = grid[i * (n + 1) + j + 1];
          // Split along the shorter diagonal (better-shaped triangles near the cube corners);
          // near-ties (symmetric quads) always take the p00-p11 diagonal.
          const double dA = (m.nodes[p00] - m.nodes[p11]).norm();
          const double dB = (m.nodes[p10] - m.nodes[p01]).norm();
          if (dB < dA * (1.0 - 1e-12)) {
            m.tris.push_back({p00, p10, p01});
            m.tris.push_back({p10, p11, p01});
          } else {
            m.tris.push_back({p00, p10, p11});
            m.tris.push_back({p00, p11, p01});
          }
        }
    }
  }
  return m;
}

TriMesh make_spheroid(int n, double r_long, double aspect, double tilt_deg) {
  if (!(aspect > 0)) throw std::invalid_argument("make_spheroid: aspect must be > 0");
  TriMesh m = make_cubed_sphere(n, 1.0);
  // A positive diagonal scaling keeps the outward orientation.
  for (Vec3& p : m.nodes) p = Vec3(r_long * p.x(), r_long * aspect * p.y(), r_long * p.z());
  rotate_about_z(m, tilt_deg);
  return m;
}

double spheroid_equal_volume_radius(double aspect) {
  if (!(aspect > 0)) throw std::invalid_argument("spheroid_equal_volume_radius: aspect must be > 0");
  return std::cbrt(aspect);  // V = 4/3 pi * 1 * aspect * 1
}

double spheroid_equal_area_radius(double aspect) {
  if (!(aspect > 0)) throw std::invalid_argument("spheroid_equal_area_radius: aspect must be > 0");
  // Semi-axes (1, aspect, 1): two equal axes of length 1, symmetry axis of length c = aspect.
  const double c = aspect;
  double area;
  if (c <= 1.0) {
    // Oblate: S = 2 pi (1 + c^2 atanh(e) / e), e = sqrt(1 - c^2).
    const double e = std::sqrt(1.0 - c * c);
    const double atanh_e_over_e = e < 1e-4 ? 1.0 + e * e / 3.0 + e * e * e * e / 5.0 : std::atanh(e) / e;
    area = 2.0 * std::numbers::pi * (1.0 + c * c * atanh_e_over_e);
  } else {
    // Prolate (aspect > 1): S = 2 pi (1 + c asin(e) / e), e = sqrt(1 - 1/c^2).
    const double e = std::sqrt(1.0 - 1.0 / (c * c));
    const double asin_e_over_e = e < 1e-4 ? 1.0 + e * e / 6.0 + 3.0 * e * e * e * e / 40.0 : std::asin(e) / e;
    area = 2.0 * std::numbers::pi * (1.0 + c * asin_e_over_e);
  }
  return std::sqrt(area / (4.0 * std::numbers::pi));
}

TriMesh make_biconcave(int n, double r_rim, double tilt_deg) {
  // Evans & Fung, eq 38 with the negative C2 of the original (docs/method.md#physics-notes).
  constexpr double C0 = 0.207161, C1 = 2.002558, C2 = -1.122762;
  TriMesh m = make_cubed_sphere(n, 1.0);
  // (x, y, z) -> (x, y f(rho), z) with f > 0 on [0, 1] (f >= C0) has a positive Jacobian, so the
  // map keeps the outward orientation; |y| = sqrt(1 - rho^2) on the sphere gives eq 38 exactly.
  for (Vec3& p : m.nodes) {
    const double rho2 = p.x() * p.x() + p.z() * p.z();
    const double f = 0.5 * (C0 + C1 * rho2 + C2 * rho2 * rho2);
    p = r_rim * Vec3(p.x(), p.y() * f, p.z());
  }
  rotate_about_z(m, tilt_deg);
  return m;
}

double biconcave_unit_rim_area() {
  // n = 64 is converged to ~1e-4 relative; computed once (thread-safe static initialisation).
  static const double area = [] {
    const TriMesh m = make_biconcave(64, 1.0, 0.0);
    return surface_area(m.nodes, m.tris);
  }();
  return area;
}

void orient_outward(TriMesh& mesh) {
  if (enclosed_volume(mesh.nodes, mesh.tris) >= 0) return;
  for (Triangle& t : mesh.tris) std::swap(t[1], t[2]);
}

MeshQuality mesh_quality(const TriMesh& mesh) {
  MeshQuality q;
  if (mesh.tris.empty()) return q;
  q.area_min = q.edge_min = std::numeric_limits<double>::infinity();
  for (const Triangle& t : mesh.tris) {
    const Vec3 &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]];
    const double area = triangle_area(a, b, c);
    q.area_min = std::min(q.area_min, area);
    q.area_max = std::max(q.area_max, area);
    for (double e : {(b - a).norm(), (c - b).norm(), (a - c).norm()}) {
      q.edge_min = std::min(q.edge_min, e);
      q.edge_max = std::max(q.edge_max, e);
    }
  }
  q.area_ratio = q.area_max > 0 ? q.area_min / q.area_max : 0.0;
  return q;
}

void translate(TriMesh& mesh, const Vec3& shift) {
  for (Vec3& p : mesh.nodes) p += shift;
}

}  // namespace ghostflow::sim
