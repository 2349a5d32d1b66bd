// One run, as a story: build the scene, release the capsule at t = 0 into the developed shear flow,
// step (forces -> spread -> fluid -> interpolate -> move), watch for blow-up, emit diagnostics.
// The stages are Run's (run.hpp).
#include "sim/run/simulation.hpp"

#include "sim/run/companion_run.hpp"
#include "sim/run/run.hpp"

#include <new>
#include <stdexcept>

namespace ghostflow::sim {

RunSummary run_simulation(const Scene& scene, ResultSink& sink, const Checkpoint* resume) {
  Run run(scene, sink, resume);
  while (run.step()) {
  }
  return run.finish();
}

RunSummary run_simulation_reporting_errors(const Scene& scene, ResultSink& sink, const Checkpoint* resume) noexcept {
  try {
    return run_with_companion(scene, sink, resume);
  } catch (const std::bad_alloc&) {
    // Under the job process's address-space limit this is the run outgrowing its estimate.
    RunSummary r;
    r.status = RunSummary::Status::failed;
    r.error_code = "out_of_memory";
    r.error_message = "the run could not allocate the memory it needed (the job process's address-space limit, or "
                      "the machine's memory): make the job smaller (grid, mesh, outputs) or raise --job-memory-limit";
    return r;
  } catch (const std::exception& e) {
    RunSummary r;
    r.status = RunSummary::Status::failed;
    r.error_code = "internal_error";
    r.error_message = e.what();
    return r;
  }
}

}  // namespace ghostflow::sim
