#include "sim/diagnostics/membrane_phase.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ghostflow::sim {

MembranePhase::MembranePhase(const Positions& x0, const std::vector<int>& nodes, double z_plane) {
  if (nodes.size() < 2) throw std::invalid_argument("a membrane phase needs at least two nodes");
  // The band of nodes nearest the plane: within 5 % of the capsule's extent of the nearest one.
  double z_near = 1e300, extent = 0;
  Vec3 c = Vec3::Zero();
  for (const int i : nodes) {
    z_near = std::min(z_near, std::abs(x0[i].z() - z_plane));
    c += x0[i];
  }
  c /= double(nodes.size());
  for (const int i : nodes) extent = std::max(extent, (x0[i] - c).norm());
  const double band = z_near + 0.05 * extent;
  const auto in_band = [&](int i) { return std::abs(x0[i].z() - z_plane) <= band; };
  const auto planar = [&](int i) { return Vec3(x0[i].x() - c.x(), x0[i].y() - c.y(), 0.0); };
  // A: the farthest from the axis through the centroid; B: the farthest on the other side.
  double best = -1;
  for (const int i : nodes)
    if (in_band(i) && planar(i).squaredNorm() > best) {
      best = planar(i).squaredNorm();
      a_ = i;
    }
  const Vec3 dir = planar(a_).normalized();
  best = 1e300;
  for (const int i : nodes)
    if (in_band(i) && planar(i).dot(dir) < best) {
      best = planar(i).dot(dir);
      b_ = i;
    }
}

double MembranePhase::chord_deg(const Positions& x) const {
  const Vec3 d = x[a_] - x[b_];
  return std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi;
}

double MembranePhase::add(double t, const Positions& x) {
  const double raw = chord_deg(x);
  const double now = phase_.empty() ? raw : phase_.back() + std::remainder(raw - phase_.back(), 360.0);
  t_.push_back(t);
  phase_.push_back(now);
  return now;
}

MembranePhaseSummary MembranePhase::summary() const {
  MembranePhaseSummary s;
  s.samples = phase_.size();
  if (phase_.size() < 2) return s;
  s.rotation_deg = phase_.back() - phase_.front();
  // The times the chord has turned by k half turns from its start, interpolated between samples.
  // Each half turn counts once, the first time it is reached (a phase that wavers back and forth
  // across a multiple of 180 degrees has not turned again).
  std::vector<double> crossings;
  for (std::size_t i = 1; i < phase_.size(); ++i) {
    const double prev = std::abs(phase_[i - 1] - phase_.front()), now = std::abs(phase_[i] - phase_.front());
    while (180.0 * double(crossings.size() + 1) <= now) {
      const double target = 180.0 * double(crossings.size() + 1);
      const double w = now > prev ? (target - prev) / (now - prev) : 1.0;
      crossings.push_back(t_[i - 1] + w * (t_[i] - t_[i - 1]));
    }
  }
  s.half_turns = int(crossings.size());
  // The period from the late half turns: those that start in the last half of the run, when there
  // are at least two; otherwise every half turn after the first (which carries the start-up).
  // crossings[k] ends half turn k + 1, so the second half turn runs from crossings[0].
  if (crossings.size() < 3) return s;
  const double t_late = t_.front() + 0.5 * (t_.back() - t_.front());
  std::size_t from = 0;
  const auto late = std::find_if(crossings.begin(), crossings.end(), [&](double tc) { return tc >= t_late; });
  if (crossings.end() - late >= 3) from = std::size_t(late - crossings.begin());
  const double half = (crossings.back() - crossings[from]) / double(crossings.size() - 1 - from);
  s.period = 2 * half;
  return s;
}

void MembranePhase::save(StateWriter& w) const {
  w.reals(t_);
  w.reals(phase_);
}

void MembranePhase::load(StateReader& r) {
  t_ = r.reals();
  phase_ = r.reals();
}

}  // namespace ghostflow::sim
