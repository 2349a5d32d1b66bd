#include "jobs/slurm_job.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace ghostflow::server {

SlurmJobFiles::SlurmJobFiles(const std::filesystem::path& root, long long job_id)
    : dir(root / std::to_string(job_id)),
      request(dir / "request"),
      frames(dir / "frames"),
      log(dir / "slurm.log"),
      slurm_id(dir / "slurm_id"),
      seen_end(dir / "slurm_seen_end"),
      submitting(dir / "slurm_submitting") {}

std::string submission_token() {
  std::random_device entropy;
  const unsigned long long bits = (static_cast<unsigned long long>(entropy()) << 32) ^ entropy();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", bits);
  return hex;
}

std::string job_submission_name(long long job_id, const std::string& token) {
  return "ghostflow-" + std::to_string(job_id) + "-" + token;
}

std::string array_submission_name(long long sweep_id, const std::string& token) {
  return "ghostflow-sweep-" + std::to_string(sweep_id) + "-" + token;
}

void write_submission_mark(const SlurmJobFiles& files, const SubmissionMark& mark) {
  std::ofstream f(files.submitting, std::ios::trunc);
  f << mark.name;
  if (mark.task) f << ' ' << *mark.task;
  f << '\n';
  if (!f.flush()) throw std::runtime_error("cannot write " + files.submitting.string());
}

std::optional<SubmissionMark> read_submission_mark(const SlurmJobFiles& files) {
  std::ifstream f(files.submitting);
  SubmissionMark mark;
  if (!(f >> mark.name)) return std::nullopt;
  std::size_t task = 0;
  if (f >> task) mark.task = task;
  return mark;
}

std::vector<std::string> squeue_arguments(const SubmissionMark& mark) {
  // %F: an array's id for its tasks and for its pending remainder alike, the job's own otherwise.
  // --all: hidden partitions and those of other groups too, where the job may have gone.
  return {"--noheader", "--all", "--states=all", "--format=%F", "--name=" + mark.name};
}

std::string slurm_id_from_squeue(const std::string& squeue_output, const SubmissionMark& mark) {
  std::istringstream lines(squeue_output);
  for (std::string line; std::getline(lines, line);) {
    line.erase(0, line.find_first_not_of(' '));
    line.erase(line.find_last_not_of(' ') + 1);
    if (line.empty() || line.find_first_not_of("0123456789") != std::string::npos) continue;
    return mark.task ? line + "_" + std::to_string(*mark.task) : line;
  }
  return {};
}

std::string parsable_job_id(const std::string& sbatch_output) {
  std::string id = sbatch_output.substr(sbatch_output.find_last_of('\n') + 1);
  id = id.substr(0, id.find(';'));
  return !id.empty() && id.find_first_not_of("0123456789") == std::string::npos ? id : std::string();
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

// What every submission says: its name, resources, the pre-timeout signal, its log, and the
// daemon's placement settings.
std::vector<std::string> common_arguments(const std::string& name, const SlurmResources& r, const SlurmSettings& settings,
                                          const std::string& output) {
  std::vector<std::string> a = {"--parsable",
                                "--job-name=" + name,
                                "--cpus-per-task=" + std::to_string(r.cpus),
                                "--mem=" + std::to_string(r.memory_mib) + "M",
                                "--time=" + std::to_string(r.time_minutes),
                                "--signal=B:USR1@60",
                                // The daemon requeues a lost job itself, from its latest
                                // checkpoint; Slurm's own requeue (after a node failure) would
                                // rerun the request file, which holds the state it started from.
                                "--no-requeue",
                                "--output=" + output};
  if (!settings.partition.empty()) a.push_back("--partition=" + settings.partition);
  if (!settings.account.empty()) a.push_back("--account=" + settings.account);
  a.insert(a.end(), settings.extra.begin(), settings.extra.end());
  return a;
}

}  // namespace

std::vector<std::string> sbatch_arguments(const std::string& name, const SlurmResources& r, const SlurmSettings& settings,
                                          const SlurmJobFiles& files, const std::filesystem::path& executable) {
  std::vector<std::string> a = common_arguments(name, r, settings, files.log.string());
  // exec: the job process is the batch step's shell itself, so that Slurm's signals reach it.
  // GHOSTFLOW_DETACHED_JOB: its parent is slurmstepd, not a daemon whose death should end it.
  a.push_back("--wrap=GHOSTFLOW_DETACHED_JOB=1 exec " + shell_quoted(executable.string()) + " job-process < " +
              shell_quoted(files.request.string()) + " > " + shell_quoted(files.frames.string()));
  return a;
}

std::vector<std::string> sbatch_array_arguments(const std::string& name, long long sweep_id,
                                                const std::vector<long long>& job_ids, const SlurmResources& r,
                                                const SlurmSettings& settings, const std::filesystem::path& executable) {
  const std::string sweep = std::to_string(sweep_id);
  std::vector<std::string> a =
      common_arguments(name, r, settings, (settings.dir / ("sweep-" + sweep + "-%A_%a.log")).string());
  a.push_back("--array=0-" + std::to_string(job_ids.size() - 1));
  // The task's job id: the list as the positional parameters, shifted by the task index (plain
  // sh, which --wrap runs, has no arrays).
  std::string wrap = "--wrap=set --";
  for (const long long id : job_ids) wrap.append(" ").append(std::to_string(id));
  const std::string dir = shell_quoted(settings.dir.string()) + "/\"$1\"/";
  wrap += "; shift \"$SLURM_ARRAY_TASK_ID\"; GHOSTFLOW_DETACHED_JOB=1 exec " + shell_quoted(executable.string()) +
          " job-process < " + dir + "request > " + dir + "frames 2> " + dir + "slurm.log";
  a.push_back(wrap);
  return a;
}

bool SlurmJobState::ended() const {
  static const char* const still_going[] = {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED",
                                            "REQUEUED", "RESIZING", "SIGNALING", "STAGE_OUT", "REQUEUE_HOLD",
                                            "REQUEUE_FED", "UNREACHABLE"};
  return std::none_of(std::begin(still_going), std::end(still_going), [&](const char* s) { return state == s; });
}

SlurmJobState scontrol_answer(int exit_status, const std::string& output) {
  if (exit_status == 0) return parse_scontrol_job(output);
  if (output.find("Invalid job id") != std::string::npos) return {};
  SlurmJobState s{"UNREACHABLE", output.substr(0, output.find('\n'))};
  return s;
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
