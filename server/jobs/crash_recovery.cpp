#include "jobs/crash_recovery.hpp"

#include "wire/error_result.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

namespace ghostflow::server {

bool handle_lost_job(JobStore& store, const JobRecord& job, int max_attempts, const char* event, const std::string& what) {
  const auto events = store.events(job.id);
  const long lost_before = std::count_if(events.begin(), events.end(), [](const JobEvent& e) {
    return e.event == requeued_after_restart || e.event == requeued_after_crash;
  });
  const long lost = lost_before + 1;  // this one
  if (lost < max_attempts) {
    store.requeue(job.id, event);
    return true;
  }
  const nlohmann::json error = {
      {"code", "worker_crashed"},
      {"message", what + "; that is " + std::to_string(lost) + " time(s) this job was lost to a crash, so it is not run "
                  "again (--max-attempts " + std::to_string(max_attempts) + "). Its outputs up to the last checkpoint "
                  "are kept; if the job itself is the cause, make it smaller (grid, mesh, outputs)"}};
  const nlohmann::json result =
      wire::error_result(job.id, "failed", nlohmann::json::parse(job.normalised_spec, nullptr, false), error);
  store.finish(job.id, JobStatus::failed, {}, job.progress.value_or("{}"), error.dump(), result.dump());
  return false;
}

namespace {

bool is_requeue(const std::string& event) {
  return event == requeued_after_restart || event == requeued_after_crash || event == requeued_to_reattach ||
         event == requeued_at_shutdown || event == requeued_before_time_limit;
}

// Restarts in a row that found the job's Slurm job still going, since its latest submission (or
// its latest attempt at one: a daemon that died inside sbatch heard no id).
long reattaches_in_a_row(const std::vector<JobEvent>& events) {
  long n = 0;
  for (auto e = events.rbegin(); e != events.rend() && e->event != submitted_event && e->event != submitting_event; ++e)
    if (e->event == requeued_to_reattach) ++n;
  return n;
}

// The Slurm job of the job's last run, when that run was one (its latest start a submission to
// Slurm or a reattachment, not a local process): the id its event names ("job 123 ..."), or the
// name it was being submitted under when no id was heard back; empty when the run was local.
// The last run begins after the latest requeue that ended an earlier one (a requeue to follow the
// Slurm job again continues it), and a run that already said it left a Slurm job behind is local.
struct SlurmJobOfRun {
  std::string id, name;
  bool empty() const { return id.empty() && name.empty(); }
  // The argument scancel takes for it, and how the report names it.
  std::string scancel_argument() const { return id.empty() ? "--name=" + name : id; }
  std::string described() const { return id.empty() ? "named " + name : id; }
};

SlurmJobOfRun slurm_job_of_last_run(const std::vector<JobEvent>& events) {
  for (auto e = events.rbegin(); e != events.rend(); ++e) {
    if (e->event == process_started_event || e->event == left_on_slurm_event) return {};
    if (is_requeue(e->event) && e->event != requeued_to_reattach) return {};
    if (e->event == submitting_event) {
      if (e->detail.rfind("name ", 0) != 0) return {};
      const std::string name = e->detail.substr(5);
      const bool plain = !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") == std::string::npos;
      return plain ? SlurmJobOfRun{{}, name} : SlurmJobOfRun{};
    }
    if (e->event != submitted_event && e->event != reattached_event) continue;
    if (e->detail.rfind("job ", 0) != 0) return {};
    const std::string id = e->detail.substr(4, e->detail.find_first_of(" ,", 4) - 4);
    if (id.empty() || id.find_first_not_of("0123456789_") != std::string::npos) return {};
    return {id, {}};
  }
  return {};
}

}  // namespace

bool requeued_to_follow_again(JobStore& store, long long id) {
  const auto events = store.events(id);
  for (auto e = events.rbegin(); e != events.rend(); ++e)
    if (is_requeue(e->event)) return e->event == requeued_to_reattach;
  return false;
}

RecoveryReport recover_running_jobs(JobStore& store, int max_attempts, const std::function<bool(long long)>& outlived_daemon) {
  RecoveryReport report;
  const JobPage running = store.list({JobStatus::running}, 1'000'000, 0);
  for (const JobRecord& job : running.jobs) {
    const std::vector<JobEvent> events = store.events(job.id);
    if (outlived_daemon && reattaches_in_a_row(events) < max_attempts && outlived_daemon(job.id)) {
      store.requeue(job.id, requeued_to_reattach);
      report.to_reattach.push_back(job.id);
      continue;
    }
    if (!outlived_daemon) {
      if (const SlurmJobOfRun slurm = slurm_job_of_last_run(events); !slurm.empty()) {
        store.add_event(job.id, left_on_slurm_event,
                        "its Slurm job " + slurm.described() + " (from a start with --executor slurm) may still be running: "
                        "this daemon runs the job itself and neither follows nor cancels that one (scancel " +
                            slurm.scancel_argument() + ")");
        report.left_on_slurm.emplace_back(job.id, slurm.scancel_argument());
      }
    }
    const bool requeued = handle_lost_job(store, job, max_attempts, requeued_after_restart,
                                          "the daemon stopped without a clean shutdown while this job ran (a crash, "
                                          "SIGKILL or the out-of-memory killer)");
    (requeued ? report.requeued : report.failed).push_back(job.id);
  }
  return report;
}

}  // namespace ghostflow::server
