#pragma once
// A job can be lost to a crash in two ways: the daemon stopped without a clean shutdown while it
// ran (a crash, SIGKILL, the kernel's OOM killer, a power cut: the store says `running` at the
// next start), or its own job process died (a signal, the address-space limit hit outside an
// allocation the engine could report). Each time it is queued again and resumes from its last
// checkpoint (or t = 0), unless this is its `max_attempts`-th such loss: a job that crashes
// every time it runs would otherwise be requeued for ever (and, with a restart policy, crash-loop
// the daemon and every job beside it). It then fails for good with `worker_crashed`.
#include "store/job_store.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::server {

struct RecoveryReport {
  std::vector<long long> requeued;
  std::vector<long long> to_reattach;  // its work went on outside the daemon: not a loss
  std::vector<long long> failed;  // worker_crashed
  // Jobs whose last run was a Slurm job, recovered by a daemon that does not use Slurm: (job, what
  // scancel takes to cancel that Slurm job: its id, or "--name=<its --job-name>" when the daemon
  // died before it heard the id). That Slurm job may still run, and nobody follows or cancels it.
  std::vector<std::pair<long long, std::string>> left_on_slurm;
};

// The events of such requeues: their count is how many times the job was lost.
inline constexpr const char* requeued_after_restart = "requeued after restart";
inline constexpr const char* requeued_after_crash = "requeued after its process crashed";
// Not a loss: the job's process outlived the daemon (a Slurm job, jobs/slurm_executor.hpp) and is
// followed again when the job's turn comes.
inline constexpr const char* requeued_to_reattach = "requeued to follow its Slurm job again after a restart";
// The other requeues: not losses.
inline constexpr const char* requeued_at_shutdown = "interrupted by shutdown";
inline constexpr const char* requeued_before_time_limit = "stopped by Slurm before its time limit";

// One more loss of a running job (`event` one of the two above, `what` how it was lost):
// requeued, or failed with worker_crashed at the cap. True if requeued.
bool handle_lost_job(JobStore& store, const JobRecord& job, int max_attempts, const char* event, const std::string& what);

// The event of a job's run taken up again by the worker that follows it (slurm_executor.hpp), and
// of each of its submissions.
inline constexpr const char* reattached_event = "reattached to Slurm";
inline constexpr const char* submitted_event = "submitted to Slurm";
// Stored just before each sbatch (its detail: "name <the submission's --job-name>"): a daemon that
// dies before it hears the Slurm id can still name that Slurm job.
inline constexpr const char* submitting_event = "submitting to Slurm";
// A job process started on this machine (its detail: "pid N").
inline constexpr const char* process_started_event = "process started";
// A job whose last run was a Slurm job, recovered by a daemon started with `--executor local`:
// it runs again here, and its event names the Slurm job to cancel.
inline constexpr const char* left_on_slurm_event = "left running on Slurm";

// Whether the job's latest requeue was requeued_to_reattach: its worker then follows its Slurm
// job again instead of submitting a new one (and keeps the snapshots that job wrote).
bool requeued_to_follow_again(JobStore& store, long long id);

// `outlived_daemon(id)`: whether job `id`'s process is still at work (or left its outputs) outside
// the daemon; empty when none can be (local job processes die with the daemon), and then a job
// whose last run was submitted to Slurm (by an earlier start with `--executor slurm`) gets the
// left_on_slurm_event before it is requeued as lost. Such a job is
// requeued to be followed again without counting as a loss, unless the daemon has already died
// `max_attempts` times in a row while following it (its frames may be what kills it): then it is
// a lost job like any other, resubmitted from its checkpoint.
RecoveryReport recover_running_jobs(JobStore& store, int max_attempts,
                                    const std::function<bool(long long)>& outlived_daemon = {});

}  // namespace ghostflow::server
