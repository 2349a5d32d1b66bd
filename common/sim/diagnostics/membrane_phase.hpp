#pragma once
// The membrane's own rotation about the vorticity axis z, followed on material points: two nodes
// that start at the ends of the capsule's longest chord in the shear plane through its centroid.
// The angle of the chord between them, unwrapped, turns with the membrane. A tank-treading or
// swinging capsule's membrane turns through a shape whose inclination stays bounded; a tumbling
// capsule's membrane turns with the shape. Comparing this phase with the section's inclination
// (orientation_tracker.hpp) tells the two apart, and its rate gives the membrane's rotation
// period, measured instead of estimated from a steady shape (eqs 35-37).
//
// The chord is a line between two points of a centrally symmetric shape, so the period is read
// from its half turns: the times at which the phase has moved by a multiple of 180 degrees.
#include "sim/state_archive.hpp"
#include "sim/types.hpp"

#include <optional>
#include <vector>

namespace ghostflow::sim {

struct MembranePhaseSummary {
  double rotation_deg = 0;                // net turn of the markers' chord (negative: clockwise)
  int half_turns = 0;                     // completed half turns
  std::optional<double> period;           // gamma_dot*t of one full turn, from the late half turns
  std::size_t samples = 0;                // how many times the phase was sampled
};

class MembranePhase {
 public:
  // `nodes`: the capsule's node indices into x0; z_plane: the shear plane through its centroid.
  MembranePhase(const Positions& x0, const std::vector<int>& nodes, double z_plane);

  // The chord's angle at x, unwrapped against the last call (samples must be close enough that
  // it turns by less than 90 degrees between them: the vorticity turns it at ~29 degrees per unit
  // of gamma_dot*t). Records (t, angle) for the summary.
  double add(double t, const Positions& x);
  double last_deg() const { return phase_.empty() ? 0.0 : phase_.back(); }
  MembranePhaseSummary summary() const;

  int marker_a() const { return a_; }
  int marker_b() const { return b_; }
  // The recorded phase, for a checkpoint (the markers come from x0, as at the start).
  void save(StateWriter& w) const;
  void load(StateReader& r);

 private:
  double chord_deg(const Positions& x) const;
  int a_ = 0, b_ = 0;
  std::vector<double> t_, phase_;
};

}  // namespace ghostflow::sim
