#pragma once
// What a checkpoint holds besides the state of each part of the run (positions, diagnostics,
// stability watches, fluid): a header that says which run it belongs to and what the run had
// done and spent so far. A resumed run takes its time step from here (an "auto" dt is not chosen
// again) and adds its own cost to the one before, so its result reports the whole run's.
#include "sim/run/simulation.hpp"
#include "sim/state_archive.hpp"

namespace ghostflow::sim {

struct RunCheckpointHeader {
  // The run's shape: a checkpoint of another scene (or another build's layout) is refused.
  std::int64_t nodes = 0, capsules = 0, grid = 0;
  long step = 0;
  TimeStepChoice time_step;
  double wall_s = 0;  // spent before, set-up included
  double loop_s = 0;  // of which in the time loop (for step_ms)
  WorkCounters work;
  std::optional<ImplicitSolveStats> implicit;
};

void write_header(StateWriter& w, const RunCheckpointHeader& h);
// Throws std::runtime_error for bytes that are not a checkpoint of this format.
RunCheckpointHeader read_header(StateReader& r);

}  // namespace ghostflow::sim
