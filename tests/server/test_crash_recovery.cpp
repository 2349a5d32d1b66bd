// Crash recovery's reading of a job's events: which running jobs are requeued, followed again or
// failed, and which Slurm job a daemon without Slurm names as left behind.
#include "../store/migrated_store.hpp"
#include "jobs/crash_recovery.hpp"
#include "store/job_store.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {

// A job the store says is running, with `events` (event, detail) after its claim.
long long running_job(JobStore& store, const std::vector<std::pair<std::string, std::string>>& events) {
  const long long id = store.submit({"j", 0, "{}", "{}"});
  const auto claimed = store.claim_next("worker 1");
  REQUIRE(claimed);
  REQUIRE(claimed->id == id);  // nothing else queued before it
  for (const auto& [event, detail] : events) store.add_event(id, event, detail);
  return id;
}

// How many Slurm jobs a daemon without Slurm names as left running at its start, in its report
// and in the job's events, for one running job with `events` in a store of its own.
struct LeftOnSlurm {
  std::size_t reported = 0, events = 0;
};
LeftOnSlurm left_on_slurm_after(const std::vector<std::pair<std::string, std::string>>& events);

std::size_t count_of(JobStore& store, long long id, const std::string& event) {
  const auto events = store.events(id);
  return std::size_t(std::count_if(events.begin(), events.end(), [&](const JobEvent& e) { return e.event == event; }));
}

LeftOnSlurm left_on_slurm_after(const std::vector<std::pair<std::string, std::string>>& events) {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, events);
  return {recover_running_jobs(store, 3).left_on_slurm.size(), count_of(store, id, left_on_slurm_event)};
}

}  // namespace

TEST_CASE("a daemon without Slurm names the Slurm job a running job's last run was, and requeues the job as lost",
          "[crash_recovery]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, {{submitted_event, "job 4711"}});
  const RecoveryReport r = recover_running_jobs(store, 2);
  REQUIRE(r.left_on_slurm.size() == 1);
  CHECK(r.left_on_slurm[0] == std::pair<long long, std::string>(id, "4711"));
  CHECK(r.requeued == std::vector<long long>{id});
  CHECK(count_of(store, id, left_on_slurm_event) == 1);
  CHECK(count_of(store, id, requeued_after_restart) == 1);
}

TEST_CASE("an array task followed again is named by its task id", "[crash_recovery]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, {{submitted_event, "job 80_2 (a task of its sweep's job array)"},
                                           {requeued_to_reattach, ""},
                                           {reattached_event, "job 80_2, which went on while the daemon was away"}});
  const RecoveryReport r = recover_running_jobs(store, 2);
  REQUIRE(r.left_on_slurm.size() == 1);
  CHECK(r.left_on_slurm[0] == std::pair<long long, std::string>(id, "80_2"));
}

TEST_CASE("a Slurm job that ended before the job was requeued is not named again by later local runs", "[crash_recovery]") {
  // Its Slurm run stopped before its time limit and was requeued; the run that was going on
  // when the daemon stopped was a local one in the daemon's own process (no process event).
  const LeftOnSlurm after_requeue = left_on_slurm_after({{submitted_event, "job 12"}, {requeued_before_time_limit, ""}});
  CHECK(after_requeue.reported == 0);
  CHECK(after_requeue.events == 0);
  // Nor after a local job process.
  const LeftOnSlurm after_process = left_on_slurm_after({{submitted_event, "job 13"}, {process_started_event, "pid 99"}});
  CHECK(after_process.reported == 0);
  CHECK(after_process.events == 0);
  // The same job without either: named, once.
  const LeftOnSlurm named = left_on_slurm_after({{submitted_event, "job 14"}});
  CHECK(named.reported == 1);
  CHECK(named.events == 1);
}

TEST_CASE("a job named as left on Slurm once is not named again at the next unclean stop", "[crash_recovery]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, {{submitted_event, "job 21"}});
  CHECK(recover_running_jobs(store, 3).left_on_slurm.size() == 1);
  REQUIRE(store.claim_next("worker 1"));  // its local run, in the daemon's process
  CHECK(recover_running_jobs(store, 3).left_on_slurm.empty());
  CHECK(count_of(store, id, left_on_slurm_event) == 1);
}

TEST_CASE("a daemon with Slurm follows a job whose Slurm job outlived it, and names nothing left behind", "[crash_recovery]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, {{submitted_event, "job 30"}});
  const RecoveryReport r = recover_running_jobs(store, 2, [](long long) { return true; });
  CHECK(r.to_reattach == std::vector<long long>{id});
  CHECK(r.left_on_slurm.empty());
  CHECK(requeued_to_follow_again(store, id));
}

TEST_CASE("a daemon that died between sbatch and hearing the id names the Slurm job by its submission name",
          "[crash_recovery]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, {{submitting_event, "name ghostflow-7-a1b2c3d4"}});
  const RecoveryReport r = recover_running_jobs(store, 2);
  REQUIRE(r.left_on_slurm.size() == 1);
  CHECK(r.left_on_slurm[0] == std::pair<long long, std::string>(id, "--name=ghostflow-7-a1b2c3d4"));
  const auto events = store.events(id);
  const auto left = std::find_if(events.begin(), events.end(), [](const JobEvent& e) { return e.event == left_on_slurm_event; });
  REQUIRE(left != events.end());
  CHECK_THAT(left->detail, Catch::Contains("scancel --name=ghostflow-7-a1b2c3d4"));
}

TEST_CASE("the id heard after a submission's name is what is named, and a name that is not a plain job name is not",
          "[crash_recovery]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long heard = running_job(store, {{submitting_event, "name ghostflow-8-00ff00ff"}, {submitted_event, "job 4712"}});
  const RecoveryReport r = recover_running_jobs(store, 2);
  REQUIRE(r.left_on_slurm.size() == 1);
  CHECK(r.left_on_slurm[0] == std::pair<long long, std::string>(heard, "4712"));
  // An event detail that could smuggle options into the advice is not repeated.
  CHECK(left_on_slurm_after({{submitting_event, "name x --all"}}).reported == 0);
  CHECK(left_on_slurm_after({{submitting_event, "ghostflow-9-0a0a0a0a"}}).reported == 0);
}

TEST_CASE("an array task left by a daemon that died inside sbatch is named by its array's name, and a newer attempt "
          "wins over an older run's id",
          "[crash_recovery]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, {{submitted_event, "job 31_0 (a task of its sweep's job array)"},
                                           {requeued_before_time_limit, ""},
                                           {submitting_event, "name ghostflow-sweep-4-0123456789abcdef"}});
  const RecoveryReport r = recover_running_jobs(store, 2);
  REQUIRE(r.left_on_slurm.size() == 1);
  CHECK(r.left_on_slurm[0] == std::pair<long long, std::string>(id, "--name=ghostflow-sweep-4-0123456789abcdef"));
}

TEST_CASE("reattaches before a daemon died inside sbatch do not count against the new submission", "[crash_recovery]") {
  // Followed again twice, stopped before its time limit, then a resubmission the daemon died in:
  // with --max-attempts 2 the two older reattaches must not stop the job from being followed.
  MigratedStore m;
  JobStore store(m.path);
  const long long id = running_job(store, {{submitted_event, "job 40"},
                                           {requeued_to_reattach, ""},
                                           {reattached_event, "job 40, which went on while the daemon was away"},
                                           {requeued_to_reattach, ""},
                                           {reattached_event, "job 40, which went on while the daemon was away"},
                                           {submitting_event, "name ghostflow-9-00ff00ff00ff00ff"}});
  const RecoveryReport r = recover_running_jobs(store, 2, [](long long) { return true; });
  CHECK(r.to_reattach == std::vector<long long>{id});
}
