#pragma once
// What the daemon asks of Slurm for one job and what it reads back, without running anything:
// the sbatch command line (resources from the job's estimates), scontrol's and squeue's view of
// the job, and the small files the daemon keeps beside it. slurm_executor.hpp runs the commands.
#include "admission/cost_calibration.hpp"
#include "jobs/slurm_resources.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ghostflow::sim {
struct Scene;
}

namespace ghostflow::server {

// `ghostflowd serve --executor slurm`: where jobs exchange files with the daemon, and the daemon's
// say in where they run.
struct SlurmSettings {
  std::filesystem::path dir;  // shared by the login node and the compute nodes: <dir>/<job id>/
  std::string partition;      // empty: the cluster's default
  std::string account;        // empty: the user's default
  std::vector<std::string> extra;  // more sbatch arguments, as given
  CostConstants cost;              // for the time limit
};

// The files of one job under SlurmSettings::dir. `slurm_id` names the Slurm job last submitted
// for it, `seen_end` the last one the daemon followed to its end, `submitting` a submission whose
// Slurm id is not on file yet (SubmissionMark).
struct SlurmJobFiles {
  std::filesystem::path dir, request, frames, log, slurm_id, seen_end, submitting;
  explicit SlurmJobFiles(const std::filesystem::path& root, long long job_id);
};

// The job name a submission goes to Slurm under: "ghostflow-<job id>-<token>" for a job on its
// own, "ghostflow-sweep-<sweep id>-<token>" for a sweep's job array. The token (16 random hex
// digits, new for every submission) makes the name the submission's own, so that the daemon can
// find it by name alone (SubmissionMark), however many daemons share the cluster.
std::string submission_token();
std::string job_submission_name(long long job_id, const std::string& token);
std::string array_submission_name(long long sweep_id, const std::string& token);

// Written to SlurmJobFiles::submitting before sbatch runs and removed once the Slurm id sbatch
// answered is on file: a daemon that dies between the two (sbatch has queued a job the daemon has
// no id of) leaves the mark, and its next start finds that job in squeue by its name instead of
// submitting a second one beside it, which would read the same request file and write the same
// frames file. `task`: the job's index in its sweep's array.
struct SubmissionMark {
  std::string name;
  std::optional<std::size_t> task;
};
void write_submission_mark(const SlurmJobFiles& files, const SubmissionMark& mark);  // throws when it cannot
std::optional<SubmissionMark> read_submission_mark(const SlurmJobFiles& files);
// The arguments of the squeue that lists the mark's Slurm job (any state Slurm still remembers,
// one base id a line), and the job's Slurm id in its answer: "<id>", or "<array id>_<task>" for
// an array's task; "" when Slurm has no job of that name.
std::vector<std::string> squeue_arguments(const SubmissionMark& mark);
std::string slurm_id_from_squeue(const std::string& squeue_output, const SubmissionMark& mark);

// sbatch's arguments (without "sbatch"): one batch job named `name` that runs `<executable>
// job-process` with the request file on stdin and the frames file as stdout. Sixty seconds before
// the time limit it gets SIGUSR1 (checkpoint and stop), so that a job that overruns its estimate
// resumes instead of losing its work.
std::vector<std::string> sbatch_arguments(const std::string& name, const SlurmResources& r, const SlurmSettings& settings,
                                          const SlurmJobFiles& files, const std::filesystem::path& executable);

// sbatch's arguments for a sweep's children as one job array named `name` (`--array=0-(k-1)`):
// task i runs the job process of job_ids[i] on that job's files, its stderr in that job's
// slurm.log; Slurm's own messages go to <dir>/sweep-<sweep id>-<array id>_<task>.log. Resources
// cover every child.
std::vector<std::string> sbatch_array_arguments(const std::string& name, long long sweep_id,
                                                const std::vector<long long>& job_ids, const SlurmResources& r,
                                                const SlurmSettings& settings, const std::filesystem::path& executable);

// `scontrol show job -o ID`: its JobState and Reason. Unknown (empty state) when scontrol no
// longer knows the job (it forgets finished ones after MinJobAge).
struct SlurmJobState {
  std::string state;   // PENDING, RUNNING, COMPLETED, CANCELLED, TIMEOUT, NODE_FAIL, ..., or UNREACHABLE
  std::string reason;  // "None" when Slurm has nothing to say
  bool ended() const;  // a state after which the job runs no more (or unknown); not UNREACHABLE
};
SlurmJobState parse_scontrol_job(const std::string& text);
// What scontrol's exit status and output say: the job's state; forgotten (empty state, ended) when
// scontrol answers that the job id is invalid; UNREACHABLE, with scontrol's words as the reason,
// when it fails otherwise (slurmctld down or restarting): then nobody can tell, and the job is
// taken to go on, so that a controller's hiccup neither loses a job nor runs it twice.
SlurmJobState scontrol_answer(int exit_status, const std::string& output);

// The job id in `sbatch --parsable`'s answer: its last line, without the ";<cluster>" a federation
// adds; "" when that is not a number.
std::string parsable_job_id(const std::string& sbatch_output);

// A value for the shell: in single quotes, any single quote escaped.
std::string shell_quoted(const std::string& s);

}  // namespace ghostflow::server
