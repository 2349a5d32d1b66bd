#include "sim/diagnostics/stability_watch.hpp"

#include "sim/membrane/geometry.hpp"

#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {
namespace {

Vec3 normal_of(const Positions& x, const Triangle& t) {
  return (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
}

}  // namespace

StabilityWatch::StabilityWatch(const Positions& x0, const std::vector<Triangle>& tris, std::size_t first_node,
                               std::size_t node_count, int threads)
    : threads_(std::max(1, threads)),
      tris_(&tris),
      first_(first_node),
      count_(node_count ? node_count : x0.size()),
      V0_(enclosed_volume(x0, tris)),
      A0_(surface_area(x0, tris)) {
  normals_.resize(tris.size());
  for (std::size_t e = 0; e < tris.size(); ++e) normals_[e] = normal_of(x0, tris[e]);
}

std::optional<Alarm> StabilityWatch::check_velocity(const std::vector<Vec3>& u) {
  for (const Vec3& v : u)
    if (!v.allFinite()) return Alarm{"non-finite node velocity", -1};
  if (u_prev_.size() == u.size()) {
    std::size_t reversed = 0, moving = 0;
    for (std::size_t n = 0; n < u.size(); ++n) {
      const double d = u[n].dot(u_prev_[n]);
      if (u[n].squaredNorm() < 1e-20) continue;
      ++moving;
      if (d < 0) ++reversed;
    }
    const bool saw = moving > 0 && reversed > kSawtoothFraction * double(moving);
    sawtooth_run_ = saw ? sawtooth_run_ + 1 : 0;
    if (sawtooth_run_ >= kSawtoothSteps)
      return Alarm{"every-other-step (saw-tooth) oscillation of the membrane velocity", -1};
  }
  u_prev_ = u;
  return std::nullopt;
}

std::optional<Alarm> StabilityWatch::check_positions(const Positions& x,
                                                     std::span<const double> J, long step) {
  for (std::size_t n = first_; n < first_ + count_; ++n) {
    const Vec3& p = x[n];
    if (!p.allFinite()) return Alarm{"non-finite node position", -1};
    // Far beyond any physical excursion, and before grid-index arithmetic could overflow.
    if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) return Alarm{"runaway node position", -1};
  }
  int worst = -1;
  // The most distorted element: max(J, 1/J) orders elements as |log J| does, without a log per
  // element per step.
  double worst_distortion = 1.0;
  for (std::size_t e = 0; e < J.size(); ++e) {
    const double j = std::max(J[e], 1e-300);
    const double d = j > 1.0 ? j : 1.0 / j;
    if (d > worst_distortion) worst_distortion = d, worst = int(e);
  }
  if (worst >= 0 && (J[worst] < kMinAreaRatio || J[worst] > kMaxAreaRatio))
    return Alarm{"degenerate element (area ratio " + std::to_string(J[worst]) + ")", worst};
  const auto& tris = *tris_;
  // An element whose normal turns by more than 90 degrees within one step has folded over: the
  // first such element (in parallel: the smallest index; an alarm ends the run, so the normals
  // kept after it do not matter).
  const long ne = long(tris.size());
  long flipped = ne;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(min : flipped)
  for (long e = 0; e < ne; ++e) {
    const Vec3 n = normal_of(x, tris[std::size_t(e)]);
    if (n.dot(normals_[std::size_t(e)]) < 0) flipped = std::min(flipped, e);
    normals_[std::size_t(e)] = n;
  }
  if (flipped < ne) return Alarm{"inverted element (normal flipped)", int(flipped)};
  if (step % 10 == 0) {
    const double V = enclosed_volume(x, tris);
    if (!(std::abs(V / V0_ - 1.0) <= kMaxVolumeDrift))
      return Alarm{"runaway volume (V/V0 = " + std::to_string(V / V0_) + ")", worst, 0, true};
    const double A = surface_area(x, tris);
    if (!(A / A0_ <= kMaxTotalAreaRatio))
      return Alarm{"runaway area (A/A0 = " + std::to_string(A / A0_) + ")", worst};
  }
  return std::nullopt;
}

void StabilityWatch::save(StateWriter& w) const {
  w.positions(normals_);
  w.positions(u_prev_);
  w.integer(sawtooth_run_);
}

void StabilityWatch::load(StateReader& r) {
  Positions normals = r.positions();
  if (normals.size() != normals_.size()) throw std::runtime_error("checkpoint state: element count differs");
  normals_ = std::move(normals);
  u_prev_ = r.positions();
  sawtooth_run_ = int(r.integer());
}

}  // namespace ghostflow::sim
