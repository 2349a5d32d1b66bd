#include "jobs/job_runner.hpp"

#include "admission/cost_model.hpp"
#include "admission/known_fft_plans.hpp"
#include "jobs/crash_recovery.hpp"
#include "jobs/job_process.hpp"
#include "jobs/job_process_protocol.hpp"
#include "jobs/slurm_executor.hpp"
#include "jobs/snapshot_usage.hpp"
#include "jobs/store_retry.hpp"
#include "jobs/store_sink.hpp"
#include "sim/run/companion_run.hpp"
#include "sim/run/run_checkpoint.hpp"
#include "sim/run/simulation.hpp"
#include "spec/field_reader.hpp"
#include "spec/job_spec.hpp"
#include "store/fft_plan_table.hpp"
#include "wire/error_result.hpp"
#include "wire/result_json.hpp"

#include "log_text.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <cmath>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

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
  const json error = wire::error_json(code, message);
  const json result = wire::error_result(job.id, "failed", normalised, error);
  store.finish(job.id, JobStatus::failed, {}, job.progress.value_or("{}"), error.dump(), result.dump());
  return RunOutcome::failed;
}

// The job's checkpoint, if it has one the engine can read; one it cannot (written by another
// format version) is discarded with its outputs, and the job starts over.
std::optional<CheckpointRecord> usable_checkpoint(const JobRecord& job, JobStore& store) {
  auto c = store.checkpoint(job.id);
  if (!c) return c;
  try {
    sim::StateReader reader(c->state);
    sim::read_header(reader);
    return c;
  } catch (const std::exception& e) {
    spdlog::warn("job.checkpoint_discarded id={} error={}", job.id, log_quoted(e.what()));
    store.discard_checkpoint(job.id, e.what());
    return std::nullopt;
  }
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

namespace {

// A job that succeeded has put its solvers' plans (and its companion's) into the wisdom file the
// next job reads: later estimates price that grid without planning. Only a hint for the cost
// model, so a store that cannot take it loses nothing.
void record_planned_grids(JobStore& store, const sim::Scene& scene) {
  try {
    record_fft_plans(store.db(), fft_plan_key(scene), int(scene.numerics.planning));
    if (const auto sibling = sim::companion_sibling(scene))
      record_fft_plans(store.db(), fft_plan_key(sibling->scene), int(sibling->scene.numerics.planning));
  } catch (const std::exception& e) {
    spdlog::warn("fftw.planned_grid_not_recorded grid={} error={}", scene.domain.grid, log_quoted(e.what()));
  }
}

// The job's result, stored with its last outputs and the terminal status the result names. A
// store that refuses it (disk full) is waited out: the run is done, and its result must not be
// lost to a pause (unless the daemon stops meanwhile: the next start requeues the job).
RunOutcome finish_with(const JobRecord& job, JobStore& store, StoreSink& sink, const json& result,
                       const StopFlag& stop) {
  const JobStatus status = job_status_from(result.value("status", "failed")).value_or(JobStatus::failed);
  std::optional<std::string> error;
  if (result.contains("error")) error = result["error"].dump();
  const OutputBatch last = sink.take_pending();
  const std::string text = result.dump();
  write_until_stored(
      job.id, "result", [&] { store.finish(job.id, status, last, sink.progress_json(), error, text); },
      [&] { return stop.reason() == StopFlag::Reason::shutdown; });
  return outcome_of(status);
}

RunOutcome requeue_after_shutdown(const JobRecord& job, JobStore& store) {
  store.requeue(job.id, requeued_at_shutdown);
  return RunOutcome::requeued;
}

// A job stopped at --max-job-wall, after a checkpoint: it fails with wall_time_exceeded, its
// outputs up to that step kept in its result (`result`: what its run sent, if anything).
RunOutcome fail_past_wall_limit(const JobRecord& job, JobStore& store, StoreSink& sink, std::optional<json> result,
                                const json& normalised, const StopFlag& stop, double limit_s) {
  const auto& p = sink.last_progress;
  const json error = {
      {"code", "wall_time_exceeded"},
      {"message", "the job ran past this daemon's wall-time limit of " + spec::format_number(limit_s) +
                      " s (--max-job-wall) and was stopped at step " + std::to_string(p.step) + " of " +
                      std::to_string(p.steps_total) + " (gamma_dot t = " + spec::format_number(p.t) +
                      "), its outputs up to there kept; make it shorter (time.end, a coarser grid) or ask the "
                      "operator for a longer limit"},
      {"step", p.step},
      {"t", p.t},
      {"limit_s", limit_s}};
  if (!result || !result->is_object()) result = wire::error_result(job.id, "failed", normalised, error);
  (*result)["status"] = "failed";
  (*result)["error"] = error;
  spdlog::warn("job.wall_time_exceeded id={} limit_s={} step={}", job.id, limit_s, p.step);
  return finish_with(job, store, sink, *result, stop);
}

RunOutcome run_in_this_process(const JobRecord& job, JobStore& store, const StopFlag& stop, const sim::Scene& scene,
                               const json& normalised, StoreSink& sink, const std::optional<sim::Checkpoint>& resume,
                               double max_job_wall_s) {
  const sim::RunSummary summary = sim::run_simulation_reporting_errors(scene, sink, resume ? &*resume : nullptr);
  const bool stopped = summary.status == sim::RunSummary::Status::cancelled;
  if (stopped && stop.reason() == StopFlag::Reason::shutdown) return requeue_after_shutdown(job, store);
  json result = wire::result_json(std::to_string(job.id), normalised, summary, sink, sink.snapshot_files());
  if (stopped && stop.reason() == StopFlag::Reason::wall_limit)
    return fail_past_wall_limit(job, store, sink, std::move(result), normalised, stop, max_job_wall_s);
  // Before it shows as succeeded: a dry run right after it prices its grid as planned.
  if (summary.status == sim::RunSummary::Status::succeeded) record_planned_grids(store, scene);
  return finish_with(job, store, sink, result, stop);
}

// What a resumed job had produced before its checkpoint, for the job process's result.
json prior_outputs(const StoreSink& sink) {
  json prior = {{"samples", json::array()}, {"histograms", json::array()}, {"profiles", json::array()},
                {"snapshots", sink.snapshot_files()}};
  for (const auto& s : sink.samples) prior["samples"].push_back(job_process::to_json(s));
  for (const auto& [t, h] : sink.histograms) prior["histograms"].push_back(job_process::to_json(t, h));
  for (const auto& p : sink.profiles) prior["profiles"].push_back(job_process::to_json(p));
  return prior;
}

// The executor seam: the job process as a child of the daemon, or as a Slurm batch job
// (`follow_again`: the Slurm job it already has, crash_recovery.hpp).
JobProcessOutcome run_on_executor(const JobRecord& job, JobStore& store, const JobProcessRequest& request, const sim::Scene& scene,
                                  StoreSink& sink, const StopFlag& stop, const JobRunSettings& settings, bool follow_again) {
  if (!settings.slurm) return run_job_process(request, sink, stop);
  const SlurmJobNotes notes{[&](const std::string& name) { store.add_event(job.id, submitting_event, "name " + name); },
                            [&](const std::string& slurm_id) {
                              const std::string array = settings.slurm_array ? " (a task of its sweep's job array)" : "";
                              store.add_event(job.id, submitted_event, "job " + slurm_id + array);
                            },
                            [&](const std::string& slurm_id) {
                              store.add_event(job.id, reattached_event,
                                              "job " + slurm_id + ", which went on while the daemon was away");
                            }};
  return run_slurm_job(job.id, request, slurm_resources(scene, settings.slurm->cost), *settings.slurm, sink, stop, notes,
                       follow_again, settings.slurm_array.get());
}

RunOutcome run_in_job_process(const JobRecord& job, JobStore& store, const StopFlag& stop, const sim::Scene& scene,
                              const json& normalised, StoreSink& sink, const std::optional<sim::Checkpoint>& resume,
                              const std::filesystem::path& snapshot_dir, const JobRunSettings& settings, bool follow_again) {
  const long long limit = settings.job_memory_limit > 0
                              ? settings.job_memory_limit
                              : address_space_limit(estimate_memory(scene), scene.numerics.threads);
  // No file the job writes (its snapshots) may grow past a few times the estimate of one.
  const long long file_limit = file_size_limit(estimate_cost(scene).snapshot_file_bytes);
  JobProcessRequest request{settings.job_executable,
                            {{"job_id", std::to_string(job.id)},
                             {"spec", json::parse(job.spec)},
                             {"normalised", normalised},
                             {"threads", scene.numerics.threads},
                             {"snapshot_dir", snapshot_dir.string()},
                             {"file_stem", file_stem_of(scene.name)},
                             {"checkpoint_every_s", settings.checkpoint_every_s},
                             {"address_space_limit", limit},
                             {"file_size_limit", file_limit},
                             {"wisdom_file", (settings.slurm ? settings.slurm->dir / "fftw_wisdom" : settings.wisdom_file).string()}},
                            {},
                            [&](int pid) { store.add_event(job.id, process_started_event, "pid " + std::to_string(pid)); }};
  if (resume) {
    request.request["resume"] = {{"step", resume->step}, {"t", resume->t}};
    request.request["prior"] = prior_outputs(sink);
    request.resume_state = resume->state;
  }
  sink.stop_keeping_outputs();  // the child builds the result; the daemon only stores
  const JobProcessOutcome out = run_on_executor(job, store, request, scene, sink, stop, settings, follow_again);
  spdlog::debug("job.process_ended id={} pid={}", job.id, out.pid);
  if (stop.reason() == StopFlag::Reason::shutdown && (!out.result || out.result->value("status", "") == "cancelled"))
    return requeue_after_shutdown(job, store);
  if (out.stopped_to_resume) {
    store.requeue(job.id, requeued_before_time_limit);
    return RunOutcome::requeued;
  }
  if (stop.reason() == StopFlag::Reason::wall_limit && (!out.result || out.result->value("status", "") == "cancelled"))
    return fail_past_wall_limit(job, store, sink, out.result, normalised, stop, settings.max_job_wall_s);
  if (out.result) {
    // Before it shows as succeeded: a dry run right after it prices its grid as planned.
    if (out.result->value("status", "") == "succeeded") record_planned_grids(store, scene);
    return finish_with(job, store, sink, *out.result, stop);
  }
  if (stop.reason() == StopFlag::Reason::cancel || out.cancelled_outside) {
    // A cancel that reached the child before it had set up its signals ends it at once, with no
    // result: still a cancel, not a crash. So does a scancel of a Slurm job that had not started.
    const json error = {{"code", "cancelled"}, {"message", "cancelled; " + (out.what.empty() ? std::string("its job process stopped before it sent a result") : out.what)}};
    return finish_with(job, store, sink,
                       wire::error_result(job.id, "cancelled", normalised, error),
                       stop);
  }
  spdlog::error("job.process_crashed id={} pid={} what={}", job.id, out.pid, log_quoted(out.what));
  return handle_lost_job(store, job, settings.max_attempts, requeued_after_crash, out.what) ? RunOutcome::requeued
                                                                                            : RunOutcome::failed;
}


}  // namespace

RunOutcome run_job(const JobRecord& job, JobStore& store, const StopFlag& stop, const JobRunSettings& settings) {
  const json normalised = json::parse(job.normalised_spec);
  sim::Scene scene;
  try {
    scene = scene_of(json::parse(job.spec), normalised);
  } catch (const std::exception& e) {
    return fail_before_start(job, store, normalised, "invalid_spec", e.what());
  }

  const std::optional<CheckpointRecord> checkpoint = usable_checkpoint(job, store);
  const auto snapshot_dir = settings.snapshots_root / std::to_string(job.id);
  std::error_code ec;
  // A resumed job keeps its earlier snapshots, and so does one whose Slurm job is followed again
  // (they are that job's).
  const bool follow_again = settings.slurm && requeued_to_follow_again(store, job.id);
  if (!checkpoint && !follow_again) std::filesystem::remove_all(snapshot_dir, ec);
  // A link in the folder's place (planted by hand) goes: the run never writes through one, and the
  // API serves nothing behind one (files/no_follow.hpp).
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(snapshot_dir, ec))) {
    spdlog::warn("job.snapshot_link_removed id={} path={}", job.id, snapshot_dir.string());
    std::filesystem::remove(snapshot_dir, ec);
  }
  if (!scene.outputs.snapshot_times.empty()) {
    std::filesystem::create_directories(snapshot_dir, ec);
    if (ec)
      return fail_before_start(job, store, normalised, "unwritable_snapshot_dir",
                               "cannot create " + snapshot_dir.string() + ": " + ec.message());
  }

  StoreSink sink(store, job.id, scene.time.end, std::lround(scene.time.end / scene.time.dt), snapshot_dir,
                 file_stem_of(scene.name), stop, FlushPolicy{.checkpoint_every_s = settings.checkpoint_every_s});
  std::optional<sim::Checkpoint> resume;
  if (checkpoint) {
    sink.resume_from(*checkpoint);
    resume = sim::Checkpoint{long(checkpoint->step), checkpoint->t, checkpoint->state};
    spdlog::info("job.resumed id={} step={} t={}", job.id, checkpoint->step, checkpoint->t);
  }
  const RunOutcome outcome = settings.job_executable.empty()
                                 ? run_in_this_process(job, store, stop, scene, normalised, sink, resume,
                                                       settings.max_job_wall_s)
                                 : run_in_job_process(job, store, stop, scene, normalised, sink, resume, snapshot_dir,
                                                      settings, follow_again);
  // What its snapshots take on disk now, for its owner's storage quota (only a count: a store
  // that cannot take it loses nothing, the next start counts again).
  try {
    store.set_snapshot_bytes(job.id, snapshot_folder_bytes(settings.snapshots_root, job.id));
  } catch (const std::exception& e) {
    spdlog::warn("job.snapshot_bytes_not_counted id={} error={}", job.id, log_quoted(e.what()));
  }
  return outcome;
}

}  // namespace ghostflow::server
