#pragma once
// Follows the inclination of the shear-plane section over a run and says how the capsule moves:
// steady (the long axis has settled), settling (still turning towards its angle), swinging (it
// oscillates about a mean) or tumbling (it turns
// past the velocity-gradient direction, as a 2:1 oblate capsule with a stress-free oblate
// reference shape does at low capillary number; Dupont et al., J. Fluid Mech. 2016).
//
// A tumbling capsule has no steady shape: its "equilibrium" values and the tank-treading period of
// eqs 35-37 (which assume a steady shape) mean nothing, and the run says so instead of reporting
// them. The long axis is a line, so angles are unwrapped modulo 180 degrees; samples must be close
// enough that the axis turns by less than 90 degrees between them (a tumbling capsule turns at most
// at about gamma_dot/2: 29 degrees per unit of gamma_dot*t).
//
// A flip is the axis passing from one half-plane about the flow direction into the next, counted
// once the angle is flip_margin_deg past the gradient direction, at the time of its last crossing:
// an axis that starts on the gradient direction (tilt 90) or wavers across it by the section's
// noise has not flipped.
//
// Regimes: "tumbling" (the axis flipped), "steady" (inclination and D settled over the last half),
// "swinging" (at least two reversals in the last half), "settling" (still turning towards its
// angle, or still deforming, its membrane having turned at least a half turn) and "undetermined"
// (neither flipped nor settled, its membrane not yet a half turn round: too short to say;
// classify_motion adds the membrane's part).
#include "sim/state_archive.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ghostflow::sim {

struct MotionSummary {
  std::string regime;                 // "tumbling", "swinging", "settling" (still turning towards
                                      // its angle at the end), "steady"
  double rotation_deg = 0;            // net turn of the long axis over the run (negative: clockwise)
  int flips = 0;                      // times the axis passed the velocity-gradient direction
  int late_flips = 0;                 // of those, in the last half of the run: 0 with flips > 0 is a
                                      // capsule that flipped early and has not since (still "tumbling")
  std::optional<double> flip_period;  // gamma_dot*t between successive flips (a half turn)
  double late_min_deg = 0, late_max_deg = 0;  // inclination range over the last half of the run,
                                              // its middle shifted by half turns into (-90, 90]
  // From the membrane's material points (membrane_phase.hpp), when the run followed them.
  std::optional<double> membrane_rotation_deg;  // net turn of the membrane, negative clockwise
  int membrane_half_turns = 0;
  std::optional<double> membrane_period;        // gamma_dot*t of one full turn of the membrane
  // The section stayed a circle to rounding (D below OrientationTracker::min_defined_D all run, a
  // very stiff sphere): no long axis to follow, so no inclination, and "undetermined".
  bool round_section = false;
  // The run's error indicators beside the regime: its grid and the capsule's volume drift.
  int grid = 0;
  std::optional<double> volume_change;          // V/V0 - 1 at the last sample
  bool tumbling() const { return regime == "tumbling"; }
};

// The regime from both the inclination and the membrane phase: a "settling" capsule whose
// membrane has not turned a half turn is "undetermined".
void classify_motion(MotionSummary& m);

// The regimes a MotionSummary names, from the calmest motion to the least known, each with what it
// means (the result schema's enum and the regime map's legend read this).
struct MotionRegime {
  const char* name;
  const char* meaning;
};
const std::vector<MotionRegime>& motion_regimes();

class OrientationTracker {
 public:
  // `taylor_D` of the same section: below min_defined_D the section is a circle to rounding and
  // its "long axis" is noise (a sphere at t = 0), so the sample is not used.
  void add(double t, double inclination_deg, double taylor_D);
  static constexpr double min_defined_D = 1e-3;
  // Nothing before two samples.
  std::optional<MotionSummary> summary() const;

  // A range below this over the last half is "steady" (the section's own noise is ~1 degree)...
  static constexpr double steady_range_deg = 2.0;
  // ... when D's range over the last half is below this fraction of its mean as well (a capsule
  // still deforming towards its shape holds its inclination near 45 degrees meanwhile).
  static constexpr double steady_D_fraction = 0.05;
  // A change of direction counts when the angle comes back by more than this.
  static constexpr double reversal_deg = 0.5;
  // A flip counts once the axis is this far past the gradient direction.
  static constexpr double flip_margin_deg = 5.0;
  // What the tracker has seen, for a checkpoint (state_archive.hpp).
  void save(StateWriter& w) const;
  void load(StateReader& r);

 private:
  std::vector<double> flip_times() const;
  std::vector<double> t_, unwrapped_, D_;
};

}  // namespace ghostflow::sim
