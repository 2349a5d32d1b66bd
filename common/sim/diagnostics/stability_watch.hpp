#pragma once
// Watches a run for numerical blow-up, which is not always a NaN (docs/method.md#physics-notes): non-finite
// velocities or positions, degenerate or inverted elements, runaway area or volume, and the
// bounded every-other-step oscillation a soft membrane settles into past the explicit limit
// (detected as u_n . u_{n+1} < 0 at most nodes, i.e. |u_n + u_{n+1}| < |u_n - u_{n+1}|, for
// several consecutive steps, on the velocity the membrane forces induce).
#include "sim/state_archive.hpp"
#include "sim/types.hpp"

#include <optional>
#include <span>
#include <string>

namespace ghostflow::sim {

struct Alarm {
  std::string reason;
  int worst_element = -1;  // within its capsule's elements
  int capsule = 0;
  bool volume_leak = false;  // the enclosed volume drifted: the immersed boundary's leak, not the membrane
};

// One watch per capsule: `tris` its triangles in the global numbering, its nodes
// [first_node, first_node + node_count) of the global array (node_count 0: all of x0). The
// velocity check looks at every node it is given.
class StabilityWatch {
 public:
  // `threads`: the job's, for the per-element checks of every step.
  StabilityWatch(const Positions& x0, const std::vector<Triangle>& tris, std::size_t first_node = 0,
                 std::size_t node_count = 0, int threads = 1);

  // Membrane-induced node velocities of this step (before the update).
  std::optional<Alarm> check_velocity(const std::vector<Vec3>& u_membrane);
  // Positions after the update, with the element area ratios of the last force evaluation.
  std::optional<Alarm> check_positions(const Positions& x, std::span<const double> area_ratio,
                                       long step);

  // Thresholds, chosen far outside what a physical run of this model reaches.
  static constexpr double kMinAreaRatio = 0.02;
  static constexpr double kMaxAreaRatio = 50.0;
  static constexpr double kMaxVolumeDrift = 0.05;
  static constexpr double kMaxTotalAreaRatio = 5.0;
  static constexpr double kSawtoothFraction = 0.5;
  static constexpr int kSawtoothSteps = 5;
  static constexpr double kMaxCoordinate = 1e6;  // in units of a

  // The watch's memory of the last step (normals, velocities, the sawtooth count), for a
  // checkpoint; V0 and A0 come from x0, as at the start.
  void save(StateWriter& w) const;
  void load(StateReader& r);

 private:
  int threads_ = 1;
  const std::vector<Triangle>* tris_;
  std::size_t first_, count_;
  double V0_, A0_;
  std::vector<Vec3> normals_;
  std::vector<Vec3> u_prev_;
  int sawtooth_run_ = 0;
};

}  // namespace ghostflow::sim
