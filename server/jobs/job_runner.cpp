#include "jobs/job_runner.hpp"

#include "jobs/store_sink.hpp"
#include "sim/simulation.hpp"
#include "spec/job_spec.hpp"
#include "wire/result_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

JobStatus job_status_of(sim::RunSummary::Status s) {
  switch (s) {
    case sim::RunSummary::Status::succeeded: return JobStatus::succeeded;
    case sim::RunSummary::Status::failed: return JobStatus::failed;
    case sim::RunSummary::Status::cancelled: return JobStatus::cancelled;
  }
  return JobStatus::failed;
}

RunOutcome outcome_of(JobStatus s) {
  switch (s) {
    case JobStatus::succeeded: return RunOutcome::succeeded;
    case JobStatus::cancelled: return RunOutcome::cancelled;
    default: return RunOutcome::failed;
  }
}

// The scene exactly as accepted at submission: the stored spec parsed again, with the thread
// count the daemon chose then (recorded in the normalised spec).
sim::Scene scene_of(const json& spec, const json& normalised) {
  sim::Scene scene = spec::parse_job(spec);
  scene.numerics.threads = normalised.at("numerics").at("threads").get<int>();
  return scene;
}

// A job that could not even start (its stored spec no longer parses, e.g. after an upgrade that
// tightened validation) still ends with a result, not in limbo.
RunOutcome fail_before_start(const JobRecord& job, JobStore& store, const json& normalised, const std::string& code,
                             const std::string& message) {
  const json error = {{"code", code}, {"message", message}};
  const json result = {{"id", std::to_string(job.id)}, {"status", "failed"}, {"spec", normalised}, {"error", error}};
  store.finish(job.id, JobStatus::failed, {}, job.progress.value_or("{}"), error.dump(), result.dump());
  return RunOutcome::failed;
}

}  // namespace

const char* to_string(RunOutcome o) {
  switch (o) {
    case RunOutcome::succeeded: return "succeeded";
    case RunOutcome::failed: return "failed";
    case RunOutcome::cancelled: return "cancelled";
    case RunOutcome::requeued: return "requeued";
  }
  return "failed";
}

RunOutcome run_job(const JobRecord& job, JobStore& store, const StopFlag& stop,
                   const std::filesystem::path& snapshots_root) {
  const json normalised = json::parse(job.normalised_spec);
  sim::Scene scene;
  try {
    scene = scene_of(json::parse(job.spec), normalised);
  } catch (const std::exception& e) {
    return fail_before_start(job, store, normalised, "invalid_spec", e.what());
  }

  const auto snapshot_dir = snapshots_root / std::to_string(job.id);
  std::error_code ec;
  std::filesystem::remove_all(snapshot_dir, ec);
  if (!scene.outputs.snapshot_times.empty()) {
    std::filesystem::create_directories(snapshot_dir, ec);
    if (ec)
      return fail_before_start(job, store, normalised, "unwritable_snapshot_dir",
                               "cannot create " + snapshot_dir.string() + ": " + ec.message());
  }

  StoreSink sink(store, job.id, scene.time.end, std::lround(scene.time.end / scene.time.dt), snapshot_dir,
                 file_stem_of(scene.name), stop);
  const sim::RunSummary summary = sim::run_simulation_reporting_errors(scene, sink);

  if (summary.status == sim::RunSummary::Status::cancelled && stop.reason() == StopFlag::Reason::shutdown) {
    store.requeue(job.id, "interrupted by shutdown");
    return RunOutcome::requeued;
  }

  const json result = wire::result_json(std::to_string(job.id), normalised, summary, sink, sink.snapshot_files());
  const JobStatus status = job_status_of(summary.status);
  std::optional<std::string> error;
  if (result.contains("error")) error = result["error"].dump();
  const OutputBatch last = sink.take_pending();
  store.finish(job.id, status, last, sink.progress_json(), error, result.dump());
  return outcome_of(status);
}

}  // namespace ghostflow::server
