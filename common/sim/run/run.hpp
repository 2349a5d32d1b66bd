#pragma once
// One run, as a story (deal.II's step-44 run(), our stages): a Run is built ready at t = 0 (or at
// its checkpoint), each step() takes one time step and says whether the run goes on, finish()
// writes the summary. run_simulation is
//   Run run(scene, sink, resume);
//   while (run.step()) {}
//   return run.finish();
// A step: forces -> spread -> fluid -> interpolate -> move, the stability and contact watches,
// the diagnostics due. What a checkpoint holds is one list of the run's parts (each_part), read
// back in the order it was written.
#include "sim/diagnostics/capsule_contact.hpp"
#include "sim/coupling/coupled_system.hpp"
#include "sim/run/result_sink.hpp"
#include "sim/run/run_checkpoint.hpp"
#include "sim/diagnostics/run_diagnostics.hpp"
#include "sim/scene.hpp"
#include "sim/run/simulation.hpp"
#include "sim/diagnostics/stability_watch.hpp"
#include "sim/time/time_integrator.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace ghostflow::sim {

class Run {
 public:
  // Builds the run's system for `job` ("dt": "auto" resolved), and sends its t = 0 diagnostics;
  // from `resume` (a checkpoint of this scene's run), its state instead. Throws for a scene the
  // engine cannot run or a checkpoint of another run.
  Run(const Scene& job, ResultSink& sink, const Checkpoint* resume);
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  // Takes the next step: false once the run has ended (its last step taken, cancelled, or failed
  // with its diagnosis in the summary).
  bool step();
  // The summary: motion, tank treading, references and the warnings of the whole run.
  RunSummary finish();

 private:
  using Clock = std::chrono::steady_clock;

  void resolve_time_step_with_system();
  void set_up_watches();
  void restore();
  // Every capsule's diagnostics due at `step`, their columns in one sample; an alarm when one
  // came out non-finite.
  std::optional<Alarm> diagnose(long step, double t);
  // The run's whole state at the end of step `done`, handed to the sink.
  void checkpoint(long done);
  // The parts of the run's state a checkpoint holds, in its order, for save and load alike.
  template <class F>
  void each_part(F&& f);
  // A run that fails at step time t keeps the state it started that step from, so a user can see
  // where it broke, and says what its membranes had become by then.
  void keep_last_good_state(double t);
  std::optional<Alarm> watch_step(long step, double t);
  bool watch_contact(long step, double t);
  std::string about(std::size_t capsule) const;

  const Clock::time_point t_start_ = Clock::now();
  Clock::time_point t_loop_;
  ResultSink& sink_;
  RunSummary r_;
  std::optional<StateReader> state_;
  std::optional<RunCheckpointHeader> resumed_;
  Scene sc_;
  std::vector<TriMesh> meshes_;
  TriMesh mesh_;
  std::optional<CoupledSystem> sys_;
  long steps_ = 0;
  long step_ = 0;  // the last step taken
  Positions x_, x_good_;  // now, and at the start of the current step (the last state that passed every check)
  std::vector<RunDiagnostics> diags_;
  std::vector<StabilityWatch> watches_;
  std::optional<CapsuleContact> contact_;
  ClosestApproach closest_;
  ContactSchedule contact_schedule_;
  std::optional<RunSnapshots> snapshots_;
  std::unique_ptr<TimeIntegrator> integrator_;
  double wall_before_ = 0, loop_before_ = 0;  // of the run before its checkpoint
  bool ended_ = false;
};

}  // namespace ghostflow::sim
