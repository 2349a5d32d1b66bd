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
#include "jobs/job_process.hpp"
#include "jobs/slurm_job.hpp"

#include <functional>
#include <string>

namespace ghostflow::server {

class SlurmArray;

JobProcessOutcome run_slurm_job(long long job_id, const JobProcessRequest& request, const SlurmResources& resources,
                                const SlurmSettings& settings, StoreSink& sink, const StopFlag& stop,
                                const std::function<void(const std::string& slurm_id)>& submitted,
                                SlurmArray* array = nullptr);

}  // namespace ghostflow::server
