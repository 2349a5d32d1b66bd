#include "jobs/slurm_job.hpp"

#include <algorithm>
#include <regex>

namespace ghostflow::server {

SlurmJobFiles::SlurmJobFiles(const std::filesystem::path& root, long long job_id)
    : dir(root / std::to_string(job_id)),
      request(dir / "request"),
      frames(dir / "frames"),
      log(dir / "slurm.log"),
      slurm_id(dir / "slurm_id") {}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<std::string> sbatch_arguments(long long job_id, const SlurmResources& r, const SlurmSettings& settings,
                                          const SlurmJobFiles& files, const std::filesystem::path& executable) {
  std::vector<std::string> a = {"--parsable",
                                "--job-name=ghostflow-" + std::to_string(job_id),
                                "--cpus-per-task=" + std::to_string(r.cpus),
                                "--mem=" + std::to_string(r.memory_mib) + "M",
                                "--time=" + std::to_string(r.time_minutes),
                                "--signal=B:USR1@60",
                                "--output=" + files.log.string()};
  if (!settings.partition.empty()) a.push_back("--partition=" + settings.partition);
  if (!settings.account.empty()) a.push_back("--account=" + settings.account);
  a.insert(a.end(), settings.extra.begin(), settings.extra.end());
  // exec: the job process is the batch step's shell itself, so that Slurm's signals reach it.
  // GHOSTFLOW_DETACHED_JOB: its parent is slurmstepd, not a daemon whose death should end it.
  a.push_back("--wrap=GHOSTFLOW_DETACHED_JOB=1 exec " + shell_quoted(executable.string()) + " job-process < " +
              shell_quoted(files.request.string()) + " > " + shell_quoted(files.frames.string()));
  return a;
}

bool SlurmJobState::ended() const {
  static const char* const still_going[] = {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED",
                                            "REQUEUED", "RESIZING", "SIGNALING", "STAGE_OUT", "REQUEUE_HOLD",
                                            "REQUEUE_FED"};
  return std::none_of(std::begin(still_going), std::end(still_going), [&](const char* s) { return state == s; });
}

SlurmJobState parse_scontrol_job(const std::string& text) {
  SlurmJobState s;
  std::smatch m;
  static const std::regex state(R"((?:^|\s)JobState=(\S+))"), reason(R"((?:^|\s)Reason=(\S+))");
  if (std::regex_search(text, m, state)) s.state = m[1];
  if (std::regex_search(text, m, reason)) s.reason = m[1];
  return s;
}

}  // namespace ghostflow::server
