#pragma once
// POST /v1/plan: the cheapest resolution (grid, mesh n, dt, integrator) of a job predicted to
// meet a relative tolerance on one final quantity, with its predicted error and run time, and
// the runner-up choices. Every candidate is admitted exactly as a submission would be (the spec
// layer's checks, this daemon's limits), so a plan never proposes what the daemon would refuse;
// the explicit steps take at most dt auto's stability bound (0.8 of the explicit limit), never
// more. Its error comes from error_model.hpp, fitted on this daemon's observations of similar
// scenes; its time from the cost model with this machine's calibrated constants.
#include "admission/cost_calibration.hpp"
#include "admission/cost_model.hpp"
#include "admission/server_limits.hpp"
#include "plan/error_model.hpp"
#include "sim/scene.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ghostflow::server {

struct PlanRequest {
  nlohmann::json job;  // without sweep; its own resolution is replaced
  double tolerance = 0;
  std::string quantity = "taylor_D";
};

struct PlanCandidate {
  int grid = 0;
  int mesh_n = 0;
  std::string integrator;
  double dt = 0;
  bool dt_auto = false;
  PredictedError error;
  double run_time_s = 0;
  double companion_s = 0;  // a companion along the dominant axis, as `submit --tolerance` adds
  nlohmann::json job;      // the job with this resolution
  sim::Scene scene;        // as admitted
};

struct Plan {
  std::vector<PlanCandidate> meeting;  // cheapest first: the choice and up to three runner-ups
  std::optional<PlanCandidate> most_accurate;  // when nothing meets the tolerance
  int considered = 0;
  int refused = 0;  // candidates the spec layer or the limits refused
  int under_resolved = 0;  // (grid, n) pairs left out: the rest mesh's edges are longer than h
};

// The resolutions tried (before the limits and the spec layer prune them).
const std::vector<int>& planned_grids();
const std::vector<int>& planned_mesh_ns();
const std::vector<std::string>& planned_integrators();

// `known`: the grids whose FFTW plans this daemon's wisdom holds (admission/cost_model.hpp), priced
// without their planning.
Plan make_plan(const PlanRequest& request, const ErrorModel& model, const ServerLimits& limits, int threads_per_job,
               const CostConstants& cost, const KnownFftPlans& known = {});

nlohmann::json to_json(const PlanCandidate& c);

}  // namespace ghostflow::server
