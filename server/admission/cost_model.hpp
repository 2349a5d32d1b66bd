#pragma once
// What a job will cost before it runs (POST /v1/jobs?dry_run=true): steps, memory and run time.
// The run time is a simple model of the measured step cost (ghostflow_bench): the fluid solve
// grows as N^3 log N, forces, spreading and interpolation as the number of membrane nodes.
// The two constants are measured on this machine at the daemon's first start (cost_calibration);
// read the estimate as "about", not as a promise.
#include "admission/cost_calibration.hpp"
#include "sim/scene.hpp"

#include <nlohmann/json.hpp>

#include <functional>

namespace ghostflow::server {

// Whether this daemon's FFTW wisdom already holds the plans of the scene's solver (its grid,
// thread count, Stokes or Navier-Stokes) at its planning effort (the store's answer:
// admission/known_fft_plans.hpp); empty: never, so every job is priced as the first on its grid.
using KnownFftPlans = std::function<bool(const sim::Scene&)>;

struct CostEstimate {
  long steps = 0;
  int nodes = 0;
  int elements = 0;
  long long fluid_bytes = 0;  // grid arrays of the fluid solver (and the force-plane profile)
  long long mesh_bytes = 0;   // membrane state, forces and delta-kernel stencils
  long long output_bytes = 0; // what the run holds of its outputs until the end (samples, histograms,
                              // profiles, the result JSON)
  long long memory_bytes = 0; // fluid + mesh + outputs: what --max-job-memory and --memory-budget count
  // On disk, once it has run: its rows in the store (the series twice: as rows and in the result),
  // its snapshot files and its checkpoint; what --max-stored-per-user counts it as beforehand.
  long long stored_bytes = 0;
  long long snapshot_file_bytes = 0;  // one VTK snapshot: the largest file the job writes
  double step_s = 0;
  double setup_s = 0;  // FFTW planning, mesh generation and, for dt auto, the power iteration
  bool fft_plans_known = false;  // the planning priced as reading wisdom (KnownFftPlans)
  double companion_s = 0;  // the companion run of outputs.error_estimate (included in run_time_s)
  double run_time_s = 0;
  CostConstants constants;
};

CostEstimate estimate_cost(const sim::Scene& scene, const CostConstants& constants = {}, const KnownFftPlans& known = {});
// The memory part alone (it needs no calibration): fluid + mesh + outputs, in bytes.
long long estimate_memory(const sim::Scene& scene);
nlohmann::json to_json(const CostEstimate& c);

}  // namespace ghostflow::server
