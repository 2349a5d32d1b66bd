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
#include <vector>

namespace ghostflow::server {

struct RecoveryReport {
  std::vector<long long> requeued;
  std::vector<long long> to_reattach;  // its work went on outside the daemon: not a loss
  std::vector<long long> failed;  // worker_crashed
};

// The events of such requeues: their count is how many times the job was lost.
inline constexpr const char* requeued_after_restart = "requeued after restart";
inline constexpr const char* requeued_after_crash = "requeued after its process crashed";
// Not a loss: the job's process outlived the daemon (a Slurm job, jobs/slurm_executor.hpp) and is
// followed again when the job's turn comes.
inline constexpr const char* requeued_to_reattach = "requeued to follow its Slurm job again after a restart";

// One more loss of a running job (`event` one of the two above, `what` how it was lost):
// requeued, or failed with worker_crashed at the cap. True if requeued.
bool handle_lost_job(JobStore& store, const JobRecord& job, int max_attempts, const char* event, const std::string& what);

// `outlived_daemon(id)`: whether job `id`'s process is still at work (or left its outputs) outside
// the daemon; empty when none can be (local job processes die with the daemon).
RecoveryReport recover_running_jobs(JobStore& store, int max_attempts,
                                    const std::function<bool(long long)>& outlived_daemon = {});

}  // namespace ghostflow::server
