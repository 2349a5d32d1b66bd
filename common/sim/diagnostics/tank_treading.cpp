// Tank-treading period, eqs 35-37.
#include "sim/diagnostics/tank_treading.hpp"

#include "sim/diagnostics/cross_section.hpp"
#include "sim/membrane/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace ghostflow::sim {

namespace {

constexpr double kPi = std::numbers::pi;

// Wraps an angle into (-pi, pi].
double wrap_angle(double a) {
  a = std::remainder(a, 2 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2 * kPi : a;
}

// Angular position, about the section centroid, of every element the plane cuts.
//
// The position is that of the element's own centroid (a material point), projected on the plane,
// not that of its cut segment's midpoint. The paper's mesh (n = 36, even) has a ring of nodes on
// the centroid plane, and the flow's mirror symmetry keeps it there to round-off: an edge of that
// ring then crosses the plane at a point set by 1e-16 noise, so segment midpoints jump by a
// quarter of an element between the two configurations, far more than the motion in dt. The
// element centroid moves only with the nodes.
std::unordered_map<int, double> element_angles(const Positions& x, const std::vector<Triangle>& tris,
                                               double z_plane) {
  const std::vector<SectionSegment> segs = cut_section(x, tris, z_plane);
  const Eigen::Vector2d c = section_shape(segs).centroid;
  std::unordered_map<int, double> phi;
  for (const SectionSegment& s : segs) {
    const Triangle& t = tris[s.tri];
    const Vec3 m = (x[t[0]] + x[t[1]] + x[t[2]]) / 3.0;
    phi.emplace(s.tri, std::atan2(m.y() - c.y(), m.x() - c.x()));
  }
  return phi;
}

}  // namespace

std::optional<TankTreading> tank_treading_period(const Positions& x_before, const Positions& x_after,
                                                 const std::vector<Triangle>& tris, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("tank_treading_period: dt must be > 0");
  // One plane for both configurations, at the mean centroid height. Cut separately at each
  // configuration's own centroid, a node ring lying on the plane (see above) would fall on
  // opposite sides of two round-off-different planes, and the two sets of cut elements would be
  // disjoint bands. Over dt the centroid height moves by O(dt) at most (zero by symmetry in shear).
  const double z_plane = 0.5 * (volume_centroid(x_before, tris).z() + volume_centroid(x_after, tris).z());
  const auto phi1 = element_angles(x_before, tris, z_plane);
  const auto phi2 = element_angles(x_after, tris, z_plane);

  struct Sample {
    double phi_ave, phi_dot;
  };
  std::vector<Sample> samples;
  for (const auto& [tri, p1] : phi1) {
    auto it = phi2.find(tri);
    if (it == phi2.end()) continue;
    const double dphi = wrap_angle(it->second - p1);  // eq 35, across the branch cut of atan2
    samples.push_back({wrap_angle(p1 + 0.5 * dphi), dphi / dt});  // eq 36
  }
  if (samples.size() < 8) return std::nullopt;
  // Tank treading means the membrane circulates one way everywhere.
  const bool all_pos = std::all_of(samples.begin(), samples.end(), [](const Sample& s) { return s.phi_dot > 0; });
  const bool all_neg = std::all_of(samples.begin(), samples.end(), [](const Sample& s) { return s.phi_dot < 0; });
  if (!all_pos && !all_neg) return std::nullopt;

  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.phi_ave < b.phi_ave; });
  // Eq 37: trapezoidal time to travel between neighbouring positions, once around the loop.
  double tau = 0;
  const std::size_t n = samples.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& a = samples[i];
    const Sample& b = samples[(i + 1) % n];
    const double step = b.phi_ave - a.phi_ave + (i + 1 == n ? 2 * kPi : 0.0);
    tau += 2 * step / (a.phi_dot + b.phi_dot);
  }
  TankTreading r;
  r.period = std::abs(tau);
  r.elements = static_cast<int>(n);
  return r;
}

}  // namespace ghostflow::sim
