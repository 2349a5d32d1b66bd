#pragma once
// Runs one job's process as a Slurm batch job instead of a child of the daemon (`ghostflowd serve
// --executor slurm`). The two talk through files on a directory shared with the compute nodes:
// the daemon writes <dir>/<id>/request (the bytes a child would read on stdin), the job writes
// its frames to <dir>/<id>/frames, which the daemon tails into the job's StoreSink as they grow.
// Files rather than the HTTP API: the job needs no route back to the daemon, no token and no
// code of its own, and the daemon alone still writes the store. A stop request becomes scancel
// with the same signals a child gets (SIGTERM cancel, SIGUSR1 checkpoint and stop); the end is the
// result frame, or the job leaving Slurm without one (scontrol says how). With `array`, the job is
// submitted as its task of a sweep's job array (jobs/slurm_array.hpp) instead of on its own.
//
// Reattaching. A daemon that dies uncleanly leaves its Slurm jobs running (or finishing) on the
// cluster, their ids on file. At the next start such a job is queued again like any lost job, but
// not counted as lost (slurm_job_outlived_daemon()); when its turn comes it is not resubmitted:
// the daemon reads its frames file again from the beginning, skips what the store already holds
// (up to the store's checkpoint, FrameRelay::skip_through_checkpoint) and follows the same Slurm
// job to its end, so the work done while the daemon was away is kept, a result written meanwhile
// included. It resubmits (after cancelling the old job) when the frames cannot lead to the
// store's state: the old job ended without leaving any, it started from a checkpoint the store no
// longer has, or its request is not this job's (a --slurm-dir reused by another data directory);
// and when the daemon died max_attempts times in a row while following it. A daemon that died
// after sbatch but before it wrote the Slurm id down finds the job by its submission's own name
// (SubmissionMark) and treats it the same way.
#include "jobs/job_process.hpp"
#include "jobs/slurm_job.hpp"

#include <functional>
#include <string>

namespace ghostflow::server {

class SlurmArray;

// What the job's events should say: the name it is about to be submitted under (before sbatch,
// so that a daemon that dies before it hears the id, restarted without Slurm, can still say which
// Slurm job to cancel), the Slurm id it was submitted under, or taken up again.
struct SlurmJobNotes {
  std::function<void(const std::string& name)> submitting;
  std::function<void(const std::string& slurm_id)> submitted;
  std::function<void(const std::string& slurm_id)> reattached;
};

// `may_reattach`: the job was requeued to follow its Slurm job again (crash_recovery.hpp); otherwise
// a leftover Slurm job of it is cancelled and a new one submitted.
JobProcessOutcome run_slurm_job(long long job_id, const JobProcessRequest& request, const SlurmResources& resources,
                                const SlurmSettings& settings, StoreSink& sink, const StopFlag& stop,
                                const SlurmJobNotes& notes, bool may_reattach, SlurmArray* array = nullptr);

// At a daemon's start, for a job the store says was running: its Slurm job (id on file under
// `slurm_dir`) is still in Slurm's queue or ended leaving frames, so its work went on while
// the daemon was away and is taken up again rather than lost.
bool slurm_job_outlived_daemon(const std::filesystem::path& slurm_dir, long long job_id);

}  // namespace ghostflow::server
