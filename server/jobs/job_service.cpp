#include "jobs/job_service.hpp"

#include "jobs/job_removal.hpp"
#include "wire/error_result.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

}  // namespace

long long JobService::submit(const NewJob& job, const Owner& owner) {
  const long long id = store_.submit(job, owner);
  pool_.notify();
  return id;
}

SubmittedSweep JobService::submit_sweep(const NewSweep& sweep, const std::vector<NewChild>& children, const Owner& owner) {
  SubmittedSweep s = store_.submit_sweep(sweep, children, owner);
  pool_.notify();
  return s;
}

// A queued job is cancelled in the store at once, with the result a client will fetch.
bool JobService::cancel_queued(const JobRecord& job) {
  const json error = wire::error_json("cancelled", "cancelled before it started");
  const json result = wire::error_result(job.id, "cancelled", json::parse(job.normalised_spec), error);
  if (!store_.cancel_queued(job.id, error.dump(), result.dump())) return false;
  spdlog::info("job.cancelled id={} (was queued)", job.id);
  return true;
}

// A job the store says is running but no worker runs: its worker gave up on a failing store
// (jobs/worker_pool.cpp) and left it so. It is cancelled in the store, as a queued one is.
bool JobService::cancel_abandoned(const JobRecord& job) {
  const json error = wire::error_json(
      "cancelled", "cancelled; it had been left running by a failure of the job store, and nothing ran it any more");
  const json result = wire::error_result(job.id, "cancelled", json::parse(job.normalised_spec), error);
  if (!store_.cancel_abandoned(job.id, error.dump(), result.dump())) return false;
  spdlog::warn("job.cancelled id={} (was left running by a store failure)", job.id);
  return true;
}

// A running job: its worker stops within one step and records it as cancelled. A second request
// while it stops is no new event.
std::optional<CancelOutcome> JobService::ask_running(long long id) {
  switch (pool_.request_cancel(id)) {
    case WorkerPool::CancelRequest::requested:
      store_.add_event(id, "cancel requested");
      spdlog::info("job.cancel_requested id={}", id);
      return CancelOutcome::requested;
    case WorkerPool::CancelRequest::already_stopping: return CancelOutcome::already_requested;
    case WorkerPool::CancelRequest::not_running: break;
  }
  return std::nullopt;
}

CancelOutcome JobService::cancel(const JobRecord& job) {
  if (const auto asked = ask_running(job.id)) return *asked;
  if (job.status == JobStatus::queued) {
    if (cancel_queued(job)) return CancelOutcome::cancelled;
    // A worker claimed it in the meantime; the claim registered its stop flag before the
    // status changed in the store, so it is now found.
    if (const auto asked = ask_running(job.id)) return *asked;
  }
  // Running in the store, and no worker has it (a claim registers in the pool before the store
  // says running, and a worker leaves the pool only after recording the end).
  if (job.status == JobStatus::running && cancel_abandoned(job)) return CancelOutcome::cancelled;
  return CancelOutcome::already_finished;
}

JobStore::RemoveOutcome JobService::remove(const JobRecord& job) {
  if (job.status == JobStatus::running && !pool_.runs(job.id)) cancel(job);
  return remove_job(store_, snapshots_root_, job.id);
}

}  // namespace ghostflow::server
