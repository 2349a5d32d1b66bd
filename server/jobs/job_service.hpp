#pragma once
// What the API does to jobs, over the store and the worker pool: submit (committed, then a worker
// woken), cancel (a queued job at once, a running one within a step, one that nothing runs any
// more in the store) and delete. The handlers call this and answer; they never reach into the
// store's lifecycle or the pool themselves.
#include "jobs/worker_pool.hpp"
#include "store/job_store.hpp"

#include <filesystem>

namespace ghostflow::server {

// requested: asked to stop by this call; already_requested: asked before (or stopping for a
// shutdown), still running.
enum class CancelOutcome { cancelled, requested, already_requested, already_finished };

class JobService {
 public:
  JobService(JobStore& store, WorkerPool& pool, std::filesystem::path snapshots_root)
      : store_(store), pool_(pool), snapshots_root_(std::move(snapshots_root)) {}

  // Committed when it returns, and an idle worker woken.
  long long submit(const NewJob& job, const Owner& owner);
  SubmittedSweep submit_sweep(const NewSweep& sweep, const std::vector<NewChild>& children, const Owner& owner);
  // One queued or running job; anything else is already_finished.
  CancelOutcome cancel(const JobRecord& job);
  // A job that is not running, with its outputs and files (one left running by a store failure,
  // which nothing runs, is cancelled first).
  JobStore::RemoveOutcome remove(const JobRecord& job);

 private:
  bool cancel_queued(const JobRecord& job);
  bool cancel_abandoned(const JobRecord& job);
  std::optional<CancelOutcome> ask_running(long long id);

  JobStore& store_;
  WorkerPool& pool_;
  std::filesystem::path snapshots_root_;
};

}  // namespace ghostflow::server
