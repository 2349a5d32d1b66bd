#pragma once
// Runs one job: builds the scene (mesh, membrane, fluid, driver), steps it in time, sends the
// diagnostics the job asked for to a ResultSink, and returns a summary.
#include "sim/membrane/mesh.hpp"
#include "sim/diagnostics/orientation_tracker.hpp"
#include "sim/reference/paper_reference.hpp"
#include "sim/run/result_sink.hpp"
#include "sim/scene.hpp"
#include "sim/diagnostics/tank_treading.hpp"
#include "sim/time/time_step_choice.hpp"

#include <memory>
#include <optional>
#include <string>

namespace ghostflow::sim {

// Counts of the work a run actually did, so tests can show that a job computes only what it needs.
struct WorkCounters {
  long force_evaluations = 0;
  long spreads = 0;
  long fluid_solves = 0;
  long interpolations = 0;
  long section_cuts = 0;       // shear-plane cross sections (taylor/inclination/profiles/tank treading)
  long histograms = 0;
  long profiles = 0;
  long snapshots = 0;
  long tank_treading = 0;
  long fluid_bytes = 0;         // bytes held by the fluid solver (grid arrays, history)
  long plane_force_bytes = 0;   // bytes of the force-plane forcing (0 for the imposed driver / Stokes)
};

// Where and why a run became numerically unstable.
struct InstabilityReport {
  long step = 0;
  double t = 0;
  int worst_element = -1;       // element with the most extreme area ratio (or -1), within its capsule
  std::string reason;           // "non-finite positions", "inverted element", ...
  double dt_stable_estimate = 0;  // largest stable dt from the linearised step (power iteration)
  int capsule = 0;                // the capsule it is about
};

// Linear-theory (Barthes-Biesel & Rallison) reference at the sample times.
struct LinearTheoryReference {
  std::vector<double> t;
  std::vector<double> taylor_D;
  double taylor_D_final_rel = 0;  // |D(end) - D_lin(end)| / D_lin(end)
  double taylor_D_max_rel = 0;    // max relative error over samples with D_lin >= 0.25 D_lin(end)
};

// Something a user should know about a result that is not a failure: the numbers are there, but
// part of what produced them is outside what the discretisation resolves. `code` is stable
// (common/wire/error_codes.cpp lists them), `message` says what and what to refine.
struct RunWarning {
  std::string code;
  std::string message;
};

// What each capsule of a run did (capsule 0's is also RunSummary::motion and ::tank_treading).
struct CapsuleOutcome {
  std::optional<MotionSummary> motion;
  std::optional<TankTreading> tank_treading;
};

// What the semi-implicit step's linear solves did over a run.
struct ImplicitSolveStats {
  long solves = 0;      // linear systems (semi_implicit one a step, ros2 two)
  long iterations = 0;  // GMRES iterations, summed over the solves
  int iterations_max = 0;  // the most in one step
  double residual_max = 0;  // the largest relative residual a step was taken with
  double tolerance = 0;
  double iterations_mean() const { return solves > 0 ? double(iterations) / double(solves) : 0.0; }
};

struct CompanionRun;  // companion_run.hpp

struct RunSummary {
  enum class Status { succeeded, failed, cancelled };
  Status status = Status::succeeded;
  std::string error_code;      // "numerical_instability", "cancelled", ...
  std::string error_message;
  std::optional<InstabilityReport> instability;
  // Capsule 0's, as in every one-capsule result; `capsules` has every capsule's.
  std::optional<TankTreading> tank_treading;  // only for a capsule that did not tumble
  std::optional<MotionSummary> motion;         // whenever the run cut shear-plane sections
  std::vector<CapsuleOutcome> capsules;        // one per capsule, for a run that succeeded
  std::vector<RunWarning> warnings;
  std::optional<ImplicitSolveStats> implicit;  // semi-implicit runs only
  TimeStepChoice time_step;                    // the dt the run took, and why
  std::optional<Checkpoint> resumed_from;      // the step and time it went on from (no state)
  std::optional<LinearTheoryReference> linear_theory;
  std::vector<PaperValue> paper;  // the paper's published numbers for this scene, if any
  MeshQuality mesh_quality;
  int nodes = 0;
  int elements = 0;
  double G = 0;
  double Ca = 0;               // eta*gamma_dot*a / G_s
  double h = 0;                // grid spacing
  double wall_s = 0;
  long steps = 0;
  double step_ms = 0;
  double final_t = 0;
  WorkCounters work;
  // The coarser sibling run of outputs.error_estimate (companion_run.hpp), when the job asked for
  // one and ran to its end.
  std::shared_ptr<const CompanionRun> companion;
  // A tumbling capsule has no steady shape: no tank-treading period, no "steady" values.
  bool tumbled() const { return motion && motion->tumbling(); }
};

// `resume`: a checkpoint this scene's run handed to its sink (ResultSink::on_checkpoint); the run
// goes on from its step with everything it had measured, and its summary counts the whole run's
// steps, work and wall time. A checkpoint of another run throws.
RunSummary run_simulation(const Scene& scene, ResultSink& sink, const Checkpoint* resume = nullptr);

// The same, for callers that must always end a job with a result (`ghostflowd run`, the daemon's
// job processes), followed by the job's companion run when outputs.error_estimate asks for one
// (companion_run.hpp): numerical failures are already in the summary; anything thrown (FFTW, a
// sink's storage, a bug) becomes a failed run with code "internal_error" and the exception's
// message, and an allocation that fails one with "out_of_memory".
RunSummary run_simulation_reporting_errors(const Scene& scene, ResultSink& sink,
                                          const Checkpoint* resume = nullptr) noexcept;


}  // namespace ghostflow::sim
