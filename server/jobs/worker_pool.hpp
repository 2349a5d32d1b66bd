#pragma once
// The job threads. Each worker owns a store connection and loops: claim the next queued job
// (priority, then FIFO), run it, repeat; it sleeps on a condition variable while the queue is
// empty. A job runs on exactly one worker: the claim is one UPDATE in the store, made under the
// pool's mutex together with the registration of the job's stop flag, so that a cancel request
// (which takes the same mutex) always finds a running job's flag. With the Slurm executor, a
// worker that claims a sweep's child claims the sweep's other queued children with it (as far as
// the memory budget allows) and submits them as one job array, each followed by a thread of its
// own until it ends: the cluster, not --workers, decides how many run at once.
#include "jobs/job_runner.hpp"
#include "jobs/stop_flag.hpp"
#include "store/job_store.hpp"

#include "jobs/slurm_job.hpp"

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <optional>
#include <vector>

namespace ghostflow::server {

struct WorkerPoolSettings {
  std::filesystem::path db_file;
  std::filesystem::path snapshots_root;  // VTK snapshots: <root>/<job id>/
  std::filesystem::path wisdom_file;     // FFTW wisdom, saved after each job
  int workers = 1;
  // Memory all running jobs together may need (their estimates, api/cost_model); 0: no budget. A
  // worker claims the queue's head only when it fits beside the running jobs (or runs alone).
  long long memory_budget = 0;
  double checkpoint_every_s = 0;          // see JobRunSettings
  std::filesystem::path job_executable;    // see JobRunSettings (empty: jobs run in the worker thread)
  long long job_memory_limit = 0;
  int max_attempts = 2;
  std::optional<SlurmSettings> slurm;  // see JobRunSettings (empty: jobs run on this machine)
  // Fair share. The most workers one owner may hold while another owner's job waits
  // (--max-running-per-user; 0: no limit; the queue is fair between owners anyway, see
  // JobStore::claim_next), and the longest one attempt of a job may run (--max-job-wall, seconds;
  // 0: no limit) before it is stopped after a checkpoint and fails with wall_time_exceeded.
  int max_running_per_user = 0;
  double max_job_wall_s = 0;
  // No job starts while the disk of `data_dir` has less free than this (--min-free-disk; 0: no
  // floor): a job that could not store its outputs would only wait on a full disk.
  std::filesystem::path data_dir;
  long long min_free_disk = 0;
};

class WorkerPool {
 public:
  explicit WorkerPool(WorkerPoolSettings settings);
  ~WorkerPool();  // shutdown()

  void start();
  // A job was queued: wake an idle worker.
  void notify();
  // Asks a job running here to stop (within one step).
  enum class CancelRequest { not_running, requested, already_stopping };
  CancelRequest request_cancel(long long id);
  int running() const;
  // Whether a worker (or a Slurm follower) of this pool runs the job now.
  bool runs(long long id) const;
  // The memory estimates of the running jobs, summed.
  long long reserved_memory() const;
  // Stops claiming, asks every running job to stop (they are requeued, see job_runner.hpp) and
  // joins the workers. Idempotent.
  void shutdown();
  // What shutdown() does first, without waiting: no new job is claimed and the running ones are
  // asked to stop (they are queued again). For the signal handler, so that no job starts while
  // the HTTP answers in flight are finished.
  void request_stop();

 private:
  struct Claimed {
    explicit Claimed(JobRecord j) : job(std::move(j)) {}
    JobRecord job;
    StopFlag flag;  // registered in running_: it must not move
  };
  void work(int index);
  std::optional<JobRecord> wait_for_job(JobStore& store, int index, StopFlag& flag);
  // Whether the data directory's disk has room for another job (logged when it turns, once).
  bool disk_has_room();
  bool disk_was_low_ = false;  // under mutex_
  // Under mutex_: whether `next` fits the memory budget beside the running jobs (its need in `needed`).
  bool fits_locked(const JobRecord& next, long long& needed) const;
  void register_locked(long long id, StopFlag& flag, long long needed);
  // The queued children of `job`'s sweep that come next in the queue, claimed and registered.
  std::vector<std::unique_ptr<Claimed>> claim_siblings(JobStore& store, int index, const JobRecord& job);
  // Forgets a job that has ended here: its flag and its memory.
  void unregister(long long id);
  // Runs one claimed job to its outcome and unregisters it.
  void run_claimed(JobStore& store, int index, const JobRecord& job, const StopFlag& flag,
                   const std::shared_ptr<SlurmArray>& array);

  WorkerPoolSettings settings_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::map<long long, StopFlag*> running_;  // flags live on their worker's stack while it runs
  std::map<long long, std::chrono::steady_clock::time_point> started_;  // when each began here
  // Stops the jobs that run past settings_.max_job_wall_s (a thread of its own, when there is one).
  void watch_wall_time();
  std::map<long long, long long> reserved_;  // memory estimate of each running job
  long long reserved_total_ = 0;
  std::vector<std::thread> threads_;
};

}  // namespace ghostflow::server
