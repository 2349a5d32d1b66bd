#pragma once
// A companion run: the job's scene once more, one step coarser along one refinement axis, run
// after the job itself, so that the difference of their final values estimates the job's own
// discretisation error (outputs.error_estimate). For a quantity of order p in the axis, refined by
// the ratio r between the two runs,
//     err(job) ~ |Q_job - Q_companion| / (r^p - 1)                 (companion coarser)
//     err(job) ~ |Q_job - Q_companion| r^p / (r^p - 1)             (companion finer)
// the Richardson estimate of two levels with the method's formal order: p = 1 in grid spacing
// (the immersed boundary method), the integrator's order in dt, 2 in element size.
//
// The siblings: grid N/2 (or 2N/3 when N/2 is below the minimum or leaves the box too small for
// the capsule plus the kernel's reach); mesh n -> round(2n/3); dt x 2, or dt / 2 when twice the
// job's step would pass the explicit limit (or not divide the run into whole steps): then the
// companion is the finer run and costs twice the job. The grid and mesh companions take the
// job's own (resolved) dt, so that only their axis changes.
#include "sim/run/result_sink.hpp"
#include "sim/scene.hpp"
#include "sim/run/simulation.hpp"

#include <memory>
#include <optional>
#include <string>

namespace ghostflow::sim {

// Formal order of the method along an axis (grid 1, mesh 2, dt the integrator's: 1 or 2).
double formal_order(CompanionAxis axis, Integrator integrator);
const char* to_string(CompanionAxis axis);

struct CompanionSibling {
  CompanionAxis axis = CompanionAxis::none;
  Scene scene;             // the companion's scene; for dt auto its dt is set from the job's dt
  double ratio = 2;        // refinement ratio between the two runs (> 1)
  double order = 1;        // formal order along the axis
  double dt_factor = 1;    // companion dt / job dt
  bool finer = false;      // the companion is the finer of the two (dt / 2)
  // The estimate's factor: err(job) = factor * |Q_job - Q_companion|.
  double error_factor() const;
};

// The sibling of a job (its outputs.companion axis), decided before the job runs with the dt the
// job predicts (a fixed dt, or dt auto's prediction): nothing, with `why_not`, when the axis has
// no coarser level (grid 8, mesh n 2, a box that does not hold a coarser kernel's reach).
std::optional<CompanionSibling> companion_sibling(const Scene& job, std::string* why_not = nullptr);

// What a companion run did: its sibling, its summary, and its final sample and histograms (the
// only outputs a companion keeps).
struct CompanionRun {
  CompanionSibling sibling;
  RunSummary summary;
  MemorySink sink;
};

// Runs the sibling after the job: `job_dt` is the dt the job took. Progress is reported to
// `job_sink` after the job's own steps (its t held at `job_end`, the companion's in companion_t,
// its wall time after `job_wall_s`), and its cancellation stops the companion too.
std::shared_ptr<const CompanionRun> run_companion(const CompanionSibling& sibling, double job_dt, long job_steps,
                                                  ResultSink& job_sink, double job_end = 0, double job_wall_s = 0);

// The job's run (from `resume`, if given) followed by its companion, if it asks for one: what
// run_simulation_reporting_errors does. A job that asks for none runs exactly as run_simulation
// alone. Only the job's own run checkpoints: a job stopped during its companion resumes from its
// last checkpoint and runs the companion again.
RunSummary run_with_companion(const Scene& scene, ResultSink& sink, const Checkpoint* resume = nullptr);

}  // namespace ghostflow::sim
