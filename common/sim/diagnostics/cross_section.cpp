// Shear-plane cross section: half-open plane cut, Green's-theorem moments, loop chaining.
#include "sim/diagnostics/cross_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

namespace ghostflow::sim {

namespace {

// A mesh edge, keyed by (min node, max node) so both triangles sharing it agree.
std::uint64_t edge_key(int i, int j) {
  if (i > j) std::swap(i, j);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}

// Where edge (i, j) crosses the plane. Interpolated from the lower-numbered node, so both
// triangles sharing the edge get bitwise the same point and chained loops close exactly.
Eigen::Vector2d edge_crossing(const Positions& x, int i, int j, double z_plane) {
  if (i > j) std::swap(i, j);
  const Vec3& p = x[i];
  const Vec3& q = x[j];
  const double t = (z_plane - p.z()) / (q.z() - p.z());  // denominators never vanish: one node is
  return Eigen::Vector2d(p.x() + t * (q.x() - p.x()),    // above, the other below the plane
                         p.y() + t * (q.y() - p.y()));
}

struct Cut {
  SectionSegment seg;
  std::uint64_t from_edge = 0, to_edge = 0;  // mesh edges holding seg.a and seg.b
};

// Cuts every triangle that has nodes on both sides (node above iff z >= z_plane). The segment
// orientation is found combinatorially rather than from e_z x n: for a triangle (v0, v1, v2)
// counter-clockwise seen from outside, with v_k the vertex alone on its side, the segment runs
// from edge (v_{k-1}, v_k) to edge (v_k, v_{k+1}) if v_k is below and the other way if above. This
// is the direction of e_z x n (interior on the left), and it stays right for triangles that lie
// nearly in the plane, where the sign of (b - a) . (e_z x n) would be round-off.
std::vector<Cut> cut_triangles(const Positions& x, const std::vector<Triangle>& tris, double z_plane) {
  std::vector<Cut> cuts;
  for (std::size_t e = 0; e < tris.size(); ++e) {
    const Triangle& t = tris[e];
    const bool up[3] = {x[t[0]].z() >= z_plane, x[t[1]].z() >= z_plane, x[t[2]].z() >= z_plane};
    if (up[0] == up[1] && up[1] == up[2]) continue;
    // The lone vertex differs from both others.
    const int k = (up[0] != up[1] && up[0] != up[2]) ? 0 : (up[1] != up[0] && up[1] != up[2]) ? 1 : 2;
    const int vk = t[k], vnext = t[(k + 1) % 3], vprev = t[(k + 2) % 3];
    int from_a = vprev, from_b = vk, to_a = vk, to_b = vnext;
    if (up[k]) {
      std::swap(from_a, to_a);
      std::swap(from_b, to_b);
    }
    Cut c;
    c.seg.a = edge_crossing(x, from_a, from_b, z_plane);
    c.seg.b = edge_crossing(x, to_a, to_b, z_plane);
    c.seg.tri = static_cast<int>(e);
    c.from_edge = edge_key(from_a, from_b);
    c.to_edge = edge_key(to_a, to_b);
    cuts.push_back(c);
  }
  return cuts;
}

}  // namespace

std::vector<SectionSegment> cut_section(const Positions& x, const std::vector<Triangle>& tris,
                                        double z_plane) {
  std::vector<SectionSegment> segs;
  for (const Cut& c : cut_triangles(x, tris, z_plane)) segs.push_back(c.seg);
  return segs;
}

SectionShape section_shape(const std::vector<SectionSegment>& segments) {
  SectionShape s;
  if (segments.empty()) return s;
  // Moments about a point on the section (not the box origin) to avoid cancellation.
  const Eigen::Vector2d o = segments.front().a;
  // Green's theorem, exact for the polygon: with w = x_a y_b - x_b y_a per segment,
  // A = sum w/2, int x = sum w (x_a + x_b)/6, int x^2 = sum w (x_a^2 + x_a x_b + x_b^2)/12,
  // int xy = sum w (2 x_a y_a + x_a y_b + x_b y_a + 2 x_b y_b)/24.
  double A = 0, Sx = 0, Sy = 0, Sxx = 0, Syy = 0, Sxy = 0;
  for (const SectionSegment& g : segments) {
    const Eigen::Vector2d a = g.a - o, b = g.b - o;
    const double w = a.x() * b.y() - b.x() * a.y();
    A += w;
    Sx += w * (a.x() + b.x());
    Sy += w * (a.y() + b.y());
    Sxx += w * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x());
    Syy += w * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y());
    Sxy += w * (2 * a.x() * a.y() + a.x() * b.y() + b.x() * a.y() + 2 * b.x() * b.y());
  }
  A /= 2;
  if (!(A > 0)) return s;
  const double cx = Sx / (6 * A), cy = Sy / (6 * A);
  // Central second moments per unit area.
  const double mxx = Sxx / (12 * A) - cx * cx;
  const double myy = Syy / (12 * A) - cy * cy;
  const double mxy = Sxy / (24 * A) - cx * cy;
  const double mean = 0.5 * (mxx + myy);
  const double dev = std::hypot(0.5 * (mxx - myy), mxy);
  const double l1 = mean + dev, l2 = std::max(mean - dev, 0.0);
  // An ellipse of semi-axes (p, q) has per-area central moments p^2/4 and q^2/4.
  const double p = 2 * std::sqrt(l1), q = 2 * std::sqrt(l2);
  s.area = A;
  s.centroid = o + Eigen::Vector2d(cx, cy);
  s.length = 2 * p;
  s.breadth = 2 * q;
  s.taylor_D = (p + q) > 0 ? (p - q) / (p + q) : 0.0;
  // Major eigenvector angle, 0.5 atan2(2 mxy, mxx - myy), lies in (-90, 90].
  double incl = 0.5 * std::atan2(2 * mxy, mxx - myy) * 180.0 / std::numbers::pi;
  if (incl <= -90.0) incl += 180.0;
  s.inclination_deg = incl;
  return s;
}

std::vector<std::vector<Eigen::Vector2d>> section_loops(const Positions& x,
                                                        const std::vector<Triangle>& tris,
                                                        double z_plane) {
  const std::vector<Cut> cuts = cut_triangles(x, tris, z_plane);
  // On a closed oriented surface each cut edge starts exactly one segment and ends another.
  std::unordered_map<std::uint64_t, std::size_t> starting_at;
  for (std::size_t i = 0; i < cuts.size(); ++i) starting_at.emplace(cuts[i].from_edge, i);
  std::vector<bool> used(cuts.size(), false);
  std::vector<std::vector<Eigen::Vector2d>> loops;
  for (std::size_t s0 = 0; s0 < cuts.size(); ++s0) {
    if (used[s0]) continue;
    std::vector<Eigen::Vector2d> loop;
    std::size_t cur = s0;
    bool closed = false;
    for (;;) {
      used[cur] = true;
      // Nodes lying exactly on the plane give zero-length segments: skip repeated points.
      if (loop.empty() || loop.back() != cuts[cur].seg.a) loop.push_back(cuts[cur].seg.a);
      auto it = starting_at.find(cuts[cur].to_edge);
      if (it == starting_at.end()) break;
      if (it->second == s0) {
        closed = true;
        break;
      }
      if (used[it->second]) break;
      cur = it->second;
    }
    // A closed loop does not repeat its first point; an open chain (a non-closed mesh) keeps its end.
    if (!closed && loop.back() != cuts[cur].seg.b) loop.push_back(cuts[cur].seg.b);
    if (closed && loop.size() > 1 && loop.back() == loop.front()) loop.pop_back();
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace ghostflow::sim
