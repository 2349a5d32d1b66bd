#include "sim/diagnostics/orientation_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ghostflow::sim {

void OrientationTracker::add(double t, double inclination_deg, double taylor_D) {
  if (!std::isfinite(inclination_deg) || !(taylor_D >= min_defined_D)) return;
  const double now = unwrapped_.empty()
                         ? inclination_deg
                         : unwrapped_.back() + std::remainder(inclination_deg - unwrapped_.back(), 180.0);  // step in [-90, 90]
  t_.push_back(t);
  unwrapped_.push_back(now);
  D_.push_back(taylor_D);
}

std::vector<double> OrientationTracker::flip_times() const {
  std::vector<double> flips;
  // Half-plane k holds the angles within 90 degrees of 180 k. `settled` is the one the axis was
  // last clearly inside, `crossed_at` when it last crossed a boundary (the gradient direction).
  std::optional<double> settled;
  double crossed_at = t_.empty() ? 0.0 : t_.front();
  for (std::size_t i = 0; i < unwrapped_.size(); ++i) {
    const double a = unwrapped_[i];
    if (i > 0) {
      const double prev = unwrapped_[i - 1];
      const double k_prev = std::floor((prev + 90.0) / 180.0), k_now = std::floor((a + 90.0) / 180.0);
      if (k_now != k_prev) {
        const double edge = 180.0 * std::max(k_prev, k_now) - 90.0;
        const double w = a != prev ? (edge - prev) / (a - prev) : 0.0;
        crossed_at = t_[i - 1] + w * (t_[i] - t_[i - 1]);
      }
    }
    const double k = std::round(a / 180.0);
    if (std::abs(a - 180.0 * k) > 90.0 - flip_margin_deg) continue;  // near a boundary: inside neither
    if (settled)
      for (double n = std::abs(k - *settled); n > 0; --n) flips.push_back(crossed_at);
    settled = k;
  }
  return flips;
}

void classify_motion(MotionSummary& m) {
  if (m.regime == "settling" && m.membrane_rotation_deg && m.membrane_half_turns < 1) m.regime = "undetermined";
}

std::optional<MotionSummary> OrientationTracker::summary() const {
  if (unwrapped_.size() < 2) return std::nullopt;
  MotionSummary m;
  m.rotation_deg = unwrapped_.back() - unwrapped_.front();
  const std::vector<double> flip_at = flip_times();
  m.flips = int(flip_at.size());
  if (flip_at.size() >= 2) m.flip_period = (flip_at.back() - flip_at.front()) / double(flip_at.size() - 1);
  // The last half: long enough to hold a whole swing of a swinging capsule (half a tank-treading
  // period, ~8 gd*t for the paper's ghosts).
  const double t_late = t_.front() + 0.5 * (t_.back() - t_.front());
  for (const double tf : flip_at) m.late_flips += tf >= t_late ? 1 : 0;
  m.late_min_deg = 1e300;
  m.late_max_deg = -1e300;
  double D_min = 1e300, D_max = -1e300, D_sum = 0;
  int late = 0;
  for (std::size_t i = 0; i < t_.size(); ++i)
    if (t_[i] >= t_late) {
      m.late_min_deg = std::min(m.late_min_deg, unwrapped_[i]);
      m.late_max_deg = std::max(m.late_max_deg, unwrapped_[i]);
      D_min = std::min(D_min, D_[i]);
      D_max = std::max(D_max, D_[i]);
      D_sum += D_[i];
      ++late;
    }
  const bool D_settled = D_max - D_min <= steady_D_fraction * D_sum / late;
  // The range as the section reads angles: shifted by whole half turns so that its middle lies in
  // (-90, 90] (a capsule that started at tilt 90 and swings about 20 degrees reads 14..26, not
  // -166..-154).
  const double shift = 180.0 * std::ceil((0.5 * (m.late_min_deg + m.late_max_deg) - 90.0) / 180.0);
  m.late_min_deg -= shift;
  m.late_max_deg -= shift;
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
  else if (m.late_max_deg - m.late_min_deg <= steady_range_deg && D_settled)
    m.regime = "steady";
  else
    m.regime = reversals >= 2 ? "swinging" : "settling";
  return m;
}

void OrientationTracker::save(StateWriter& w) const {
  w.reals(t_);
  w.reals(unwrapped_);
  w.reals(D_);
}

void OrientationTracker::load(StateReader& r) {
  t_ = r.reals();
  unwrapped_ = r.reals();
  D_ = r.reals();
}

const std::vector<MotionRegime>& motion_regimes() {
  static const std::vector<MotionRegime> regimes = {
      {"steady", "inclination and D settled over the last half of the run"},
      {"settling", "still turning towards its angle, or still deforming, while the membrane turns"},
      {"swinging", "the long axis oscillates about a mean (at least two reversals in the last half)"},
      {"tumbling", "the long axis flipped past the velocity-gradient direction"},
      {"undetermined", "the run is too short to say (or the section stayed round)"},
  };
  return regimes;
}

}  // namespace ghostflow::sim
