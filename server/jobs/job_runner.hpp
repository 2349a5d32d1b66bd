#pragma once
// One claimed job, start (or its checkpoint) to end: the stored spec -> a scene, the engine run
// through a StoreSink, and the outcome recorded (finished with its result, or requeued when the
// daemon is stopping, with a checkpoint to resume from).
#include "jobs/slurm_job.hpp"
#include "jobs/stop_flag.hpp"
#include "store/job_store.hpp"

#include <filesystem>
#include <memory>
#include <optional>

namespace ghostflow::server {

class SlurmArray;

enum class RunOutcome { succeeded, failed, cancelled, requeued };
const char* to_string(RunOutcome o);

struct JobRunSettings {
  std::filesystem::path snapshots_root;  // VTK snapshots go to <root>/<id>/ (emptied when the job starts over)
  // A running job checkpoints at least this often (seconds; 0: only when the daemon stops it); a
  // job with a checkpoint (store/checkpoint_table.hpp) resumes from it.
  double checkpoint_every_s = 0;
  // The ghostflowd binary: each job runs in a child process of its own (jobs/job_process.hpp).
  // Empty: in this thread (tests and tools that have no binary to start).
  std::filesystem::path job_executable;
  long long job_memory_limit = 0;  // the child's RLIMIT_AS; 0: from the job's estimate
  // FFTW wisdom the job process loads and saves (jobs/wisdom_file.hpp); a Slurm job uses
  // <slurm dir>/fftw_wisdom instead, measured on the compute nodes. Empty: none.
  std::filesystem::path wisdom_file;
  int max_attempts = 2;            // crashes of its process (and unclean daemon stops) before it fails
  // The executor: with these, the job process is a Slurm batch job (jobs/slurm_executor.hpp)
  // instead of a child of the daemon. Needs job_executable.
  std::optional<SlurmSettings> slurm;
  // With slurm: the job array this job is a task of (a sweep's children claimed together,
  // jobs/slurm_array.hpp); empty: its own sbatch.
  std::shared_ptr<SlurmArray> slurm_array;
  // --max-job-wall (seconds; 0: none): the pool stops a job running longer than this in one
  // attempt (StopFlag::Reason::wall_limit), after a checkpoint, and it fails with
  // wall_time_exceeded. Said here for the failure's message.
  double max_job_wall_s = 0;
};

RunOutcome run_job(const JobRecord& job, JobStore& store, const StopFlag& stop, const JobRunSettings& settings);

}  // namespace ghostflow::server
