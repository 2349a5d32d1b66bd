#pragma once
// The diagnostics of one capsule of a run, computed only at the steps where the job's outputs need
// them and only for the outputs it asked for: time-series samples, strain histograms, shear-plane
// profiles and the tank-treading period at the end. A run has one per capsule; their sample columns
// go into one sample per time (capsule_column names them), and RunSnapshots writes the VTK
// snapshots of all capsules together.
#include "sim/membrane/membrane_forces.hpp"
#include "sim/diagnostics/membrane_phase.hpp"
#include "sim/diagnostics/orientation_tracker.hpp"
#include "sim/run/result_sink.hpp"
#include "sim/scene.hpp"
#include "sim/run/simulation.hpp"

#include <optional>
#include <set>

namespace ghostflow::sim {

class RunDiagnostics {
 public:
  RunDiagnostics(const Scene& sc, std::size_t capsule, const MembraneForces& membrane, const Positions& x0,
                 long steps, WorkCounters& work);

  // Computes everything due at this step: adds this capsule's columns to `sample` (the run emits
  // it once every capsule has added its own) and emits histograms and profiles. Returns a message
  // if a diagnostic came out non-finite (the run must then stop: nothing non-finite is ever stored).
  std::optional<std::string> at_step(long step, double t, const Positions& x, Sample& sample, ResultSink& sink);
  // Tank treading compares the final configuration with one a few steps earlier.
  std::optional<TankTreading> tank_treading(const Positions& x_end, double dt) const;
  const std::vector<double>& sample_times() const { return sample_times_; }
  const std::vector<double>& sample_taylor() const { return sample_D_; }
  // How the capsule moved (from the inclination and the membrane phase at every sample), when
  // sections were cut.
  std::optional<MotionSummary> motion() const;
  // What the diagnostics have accumulated (samples for the references, the inclination and
  // membrane phase histories, the tank-treading configuration), for a checkpoint; the rest comes
  // from the scene and x0, as at the start.
  void save(StateWriter& w) const;
  void load(StateReader& r);

 private:
  bool wants_section() const;
  const Scene& sc_;
  std::size_t capsule_;
  const Capsule& capsule_of_;  // its nodes, triangles, reference areas and terms
  WorkCounters& work_;
  long steps_;
  long stride_;
  long tank_lag_ = 0;
  double V0_ = 0, A0_ = 0;
  std::set<long> histogram_steps_, profile_steps_;
  std::optional<Positions> x_tank_;
  std::vector<double> sample_times_, sample_D_;
  std::vector<double> areas_;
  OrientationTracker orientation_;
  std::optional<MembranePhase> phase_;  // whenever sections are cut
  std::optional<double> last_volume_ratio_;
};

// VTK snapshots of every capsule, one file per snapshot time (the cells carry each element's area
// ratio E/E0).
class RunSnapshots {
 public:
  RunSnapshots(const Scene& sc, const MembraneForces& membrane, long steps, WorkCounters& work);
  void at_step(long step, double t, const Positions& x, ResultSink& sink);
  // A snapshot whatever the schedule (the last good state of a failed run); `what` goes in its title.
  void write(double t, const Positions& x, ResultSink& sink, const std::string& what);

 private:
  const Scene& sc_;
  WorkCounters& work_;
  std::set<long> steps_;
  std::vector<Triangle> tris_;       // every capsule's, global numbering
  std::vector<double> reference_;    // their reference areas
  std::vector<double> areas_;
};

}  // namespace ghostflow::sim
