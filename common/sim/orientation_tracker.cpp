#include "orientation_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::sim {

void OrientationTracker::add(double t, double inclination_deg, double taylor_D) {
  if (!std::isfinite(inclination_deg) || !(taylor_D >= min_defined_D)) return;
  if (unwrapped_.empty()) {
    t_.push_back(t);
    unwrapped_.push_back(inclination_deg);
    return;
  }
  const double prev = unwrapped_.back();
  double step = std::remainder(inclination_deg - prev, 180.0);  // in [-90, 90]
  const double now = prev + step;
  // A flip: the unwrapped angle crosses an odd multiple of 90 degrees (the gradient direction).
  const double k_prev = std::floor((prev + 90.0) / 180.0), k_now = std::floor((now + 90.0) / 180.0);
  if (k_now != k_prev) {
    const double edge = 180.0 * std::max(k_prev, k_now) - 90.0;
    const double w = now != prev ? (edge - prev) / (now - prev) : 0.0;
    flip_times_.push_back(t_.back() + w * (t - t_.back()));
  }
  t_.push_back(t);
  unwrapped_.push_back(now);
}

void classify_motion(MotionSummary& m) {
  if (m.regime == "settling" && m.membrane_rotation_deg && m.membrane_half_turns < 1) m.regime = "undetermined";
}

std::optional<MotionSummary> OrientationTracker::summary() const {
  if (unwrapped_.size() < 2) return std::nullopt;
  MotionSummary m;
  m.rotation_deg = unwrapped_.back() - unwrapped_.front();
  m.flips = int(flip_times_.size());
  if (flip_times_.size() >= 2)
    m.flip_period = (flip_times_.back() - flip_times_.front()) / double(flip_times_.size() - 1);
  // The last half: long enough to hold a whole swing of a swinging capsule (half a tank-treading
  // period, ~8 gd*t for the paper's ghosts).
  const double t_late = t_.front() + 0.5 * (t_.back() - t_.front());
  for (const double tf : flip_times_) m.late_flips += tf >= t_late ? 1 : 0;
  m.late_min_deg = 1e300;
  m.late_max_deg = -1e300;
  for (std::size_t i = 0; i < t_.size(); ++i)
    if (t_[i] >= t_late) {
      m.late_min_deg = std::min(m.late_min_deg, unwrapped_[i]);
      m.late_max_deg = std::max(m.late_max_deg, unwrapped_[i]);
    }
  // Reversals of direction in the late window, each by more than the section's noise: an
  // oscillation has them, a capsule still settling towards its angle has none.
  int reversals = 0, direction = 0;
  double extreme = NAN;
  for (std::size_t i = 0; i < t_.size(); ++i) {
    if (t_[i] < t_late) continue;
    const double a = unwrapped_[i];
    if (std::isnan(extreme)) {
      extreme = a;
    } else if (direction == 0) {  // the first move beyond the noise sets the direction
      if (std::abs(a - extreme) > reversal_deg) {
        direction = a > extreme ? 1 : -1;
        extreme = a;
      }
    } else if (direction * (a - extreme) > 0) {
      extreme = a;
    } else if (std::abs(a - extreme) > reversal_deg) {
      ++reversals;
      direction = -direction;
      extreme = a;
    }
  }
  if (m.flips > 0)
    m.regime = "tumbling";
  else if (m.late_max_deg - m.late_min_deg <= steady_range_deg)
    m.regime = "steady";
  else
    m.regime = reversals >= 2 ? "swinging" : "settling";
  return m;
}

void OrientationTracker::save(StateWriter& w) const {
  w.reals(t_);
  w.reals(unwrapped_);
  w.reals(flip_times_);
}

void OrientationTracker::load(StateReader& r) {
  t_ = r.reals();
  unwrapped_ = r.reals();
  flip_times_ = r.reals();
}

}  // namespace ghostflow::sim
