// The daemon with --executor slurm against a real one-node Slurm cluster (start_cluster.sh, which
// ctest runs first as a fixture; SLURM_CONF points at it). Registered only with
// -DGHOSTFLOW_SLURM_TESTS=ON, under the label `slurm` (docs/operations.md#running-on-a-cluster).
#include "../integration/daemon_process.hpp"
#include "../integration/job_helpers.hpp"
#include "store/sqlite_db.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

using namespace ghostflow::test;
using json = nlohmann::json;
using namespace std::chrono_literals;

namespace {

std::string shell_output(const std::string& command) {
  FILE* out = ::popen(command.c_str(), "r");
  if (!out) throw std::runtime_error("popen failed");
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, out)) text += buffer;
  ::pclose(out);
  return text;
}

// The daemon's arguments for the slurm executor on `shared`, then `more`.
std::vector<std::string> slurm_args(const TempDir& shared, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args = {"--executor", "slurm", "--slurm-dir", (shared.path() / "slurm").string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The Slurm job id the daemon recorded for job `id` (<slurm dir>/<id>/slurm_id), or "".
std::string slurm_id_of(const TempDir& shared, const std::string& id) {
  std::ifstream f(shared.path() / "slurm" / id / "slurm_id");
  std::string slurm_id;
  f >> slurm_id;
  return slurm_id;
}

bool in_squeue(const std::string& slurm_id, const std::string& state) {
  return shell_output("squeue -h -j " + slurm_id + " -o %T 2>/dev/null").find(state) != std::string::npos;
}

// Submits `job` and waits until the daemon has handed it to Slurm: its Slurm job id.
std::string submit_to_slurm(const Daemon& d, const TempDir& shared, const json& job, std::string& id) {
  id = submit(d, job);
  std::string slurm_id;
  REQUIRE(wait_until([&] { return !(slurm_id = slurm_id_of(shared, id)).empty(); }, 60s));
  return slurm_id;
}

// Waits until the daemon has submitted job `id` to Slurm again, under an id other than `before`:
// the new Slurm id, or "" when that did not happen within `timeout`.
std::string resubmitted(const TempDir& shared, const std::string& id, const std::string& before,
                        std::chrono::seconds timeout) {
  std::string now;
  return wait_until([&] { return (now = slurm_id_of(shared, id)) != before && !now.empty(); }, timeout) ? now : "";
}

// The events of job `id`, as "event: detail" lines.
std::string events_of(const Daemon& d, const std::string& id) {
  std::string lines;
  const json body = d.get("/v1/jobs/" + id + "/events").json();  // kept: a range-for over a temporary's member dangles
  for (const auto& e : body.at("events"))
    lines += e.at("event").get<std::string>() + ": " + e.at("detail").get<std::string>() + "\n";
  return lines;
}

// `ghostflow report SWEEP --markdown` against daemon `d`, without the WALL (s) column (measured,
// so it differs between any two runs).
std::string report_without_wall_time(const Daemon& d, const std::string& sweep_id) {
  const std::string text = shell_output("GHOSTFLOW_URL=http://127.0.0.1:" + std::to_string(d.port()) + " '" +
                                        GHOSTFLOW_CLI_PATH + "' report " + sweep_id + " --markdown 2>&1");
  std::istringstream in(text);
  std::string out, line;
  long wall_column = -1;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      out += line + "\n";
      continue;
    }
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    if (wall_column < 0)
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i].find("WALL") != std::string::npos) wall_column = long(i);
    if (wall_column >= 0 && wall_column < long(cells.size())) cells.erase(cells.begin() + wall_column);
    for (const auto& c : cells) out += "|" + c;
    out += "|\n";
  }
  return out;
}

// SIGKILL to every process of a Slurm job on this node, past Slurm (which turns a scancel
// --signal=KILL into a cancel): the job dies without a word, as its node failing would end it.
// How many it killed: none before slurmd has launched the job.
int kill_processes_of(const std::string& slurm_id) {
  std::istringstream pids(shell_output("scontrol listpids " + slurm_id + " 2>/dev/null"));
  std::string line;
  std::getline(pids, line);  // PID JOBID STEPID ...
  int killed = 0;
  while (std::getline(pids, line)) {
    const long pid = std::atol(line.c_str());
    if (pid > 1 && ::kill(pid_t(pid), SIGKILL) == 0) ++killed;
  }
  return killed;
}

// The job's progress has passed its checkpoint: its (resumed) process runs and reports.
bool past_its_checkpoint(const Daemon& d, const std::string& id) {
  const json s = job_status(d, id);
  return s.contains("checkpoint") && s.contains("progress") &&
         s["progress"].value("step", 0L) > s["checkpoint"].value("step", 0L) + 100;
}

// What a daemon leaves when it dies right after sbatch answered and before it wrote the Slurm id
// down: the submission's mark (the job name it was submitted under) and no Slurm id on file.
void leave_as_if_died_right_after_sbatch(const TempDir& shared, const std::string& id, const std::string& job_name) {
  const auto job_dir = shared.path() / "slurm" / id;
  std::ofstream(job_dir / "slurm_submitting") << job_name << '\n';
  std::filesystem::remove(job_dir / "slurm_id");
}

std::string job_name_in_squeue(const std::string& slurm_id) {
  std::string name = shell_output("squeue -h -t all -o %j -j " + slurm_id + " 2>/dev/null");
  name.erase(name.find_last_not_of(" \n") + 1);
  return name;
}

nlohmann::json four_grid_sweep() {
  json sweep = tiny_job(1.0, "slurm-sweep");
  sweep["sweep"] = {{"domain.grid", {12, 16, 20, 24}}};
  return sweep;
}

}  // namespace

TEST_CASE("a sweep of four children runs on the slurm executor as one job array, and reports the local executor's table",
          "[slurm]") {
  TempDir local_dir;
  Daemon local(local_dir.path());
  const auto local_sweep = local.post("/v1/jobs", four_grid_sweep().dump());
  REQUIRE(local_sweep.status == 201);
  const std::string local_sweep_id = local_sweep.json().at("sweep_id");
  const std::vector<std::string> local_ids = local_sweep.json().at("jobs");
  for (const auto& id : local_ids) REQUIRE(wait_for_status(local, id, "succeeded", 120s));

  TempDir dir;
  Daemon d(dir.path() / "data", slurm_args(dir));
  const auto r = d.post("/v1/jobs", four_grid_sweep().dump());
  REQUIRE(r.status == 201);
  const std::string sweep_id = r.json().at("sweep_id");
  const std::vector<std::string> ids = r.json().at("jobs");
  REQUIRE(ids.size() == 4);
  // One array: every child's Slurm id is "<array>_<task>" with the same array and its own task.
  std::vector<std::string> slurm_ids(4);
  REQUIRE(wait_until([&] {
    for (std::size_t i = 0; i < 4; ++i) slurm_ids[i] = slurm_id_of(dir, ids[i]);
    return std::none_of(slurm_ids.begin(), slurm_ids.end(), [](const std::string& s) { return s.empty(); });
  }, 60s));
  std::set<std::string> arrays, tasks;
  for (const auto& s : slurm_ids) {
    INFO(s);
    REQUIRE(s.find('_') != std::string::npos);
    arrays.insert(s.substr(0, s.find('_')));
    tasks.insert(s.substr(s.find('_') + 1));
  }
  CHECK(arrays.size() == 1);
  CHECK(tasks == std::set<std::string>{"0", "1", "2", "3"});
  CHECK(wait_until([&] {
    return shell_output("squeue -h -r -j " + *arrays.begin() + " -o %i 2>/dev/null").find(*arrays.begin()) != std::string::npos ||
           job_status(d, ids.back()).at("status") == "succeeded";
  }, 60s));
  CHECK_THAT(events_of(d, ids[0]), Catch::Contains("a task of its sweep's job array"));
  for (const auto& id : ids) REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  for (const auto& id : ids) CHECK(stored_samples(d, id) == expected_samples(1.0));

  const std::string local_report = report_without_wall_time(local, local_sweep_id);
  CHECK_THAT(local_report, Catch::Contains("richardson"));
  CHECK(report_without_wall_time(d, sweep_id) == local_report);
}

TEST_CASE("a Slurm job told to stop before its time limit checkpoints, is requeued and resumes to the same samples",
          "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5"});
  Daemon d(dir.path() / "data", args);
  std::string id;
  const std::string first = submit_to_slurm(d, dir, tiny_job(30.0), id);
  REQUIRE(wait_until_running(d, id, 100, 60s));
  // What Slurm does sixty seconds before the time limit (sbatch --signal=B:USR1@60).
  shell_output("scancel --batch --signal=USR1 " + first);
  REQUIRE_FALSE(resubmitted(dir, id, first, 60s).empty());
  REQUIRE(wait_for_status(d, id, "succeeded", 240s));
  CHECK_THAT(events_of(d, id), Catch::Contains("stopped by Slurm before its time limit"));
  CHECK(stored_samples(d, id) == expected_samples(30.0));  // none lost, none twice
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  CHECK(result.at("runtime").contains("resumed_from"));
}

TEST_CASE("a Slurm job that dies without a result (as on a node failure) is requeued from its checkpoint once, then fails "
          "with Slurm's state",
          "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5", "--max-attempts", "2"});
  Daemon d(dir.path() / "data", args);
  std::string id;
  const std::string first = submit_to_slurm(d, dir, tiny_job(120.0), id);
  REQUIRE(wait_until([&] { return past_its_checkpoint(d, id); }, 60s));
  REQUIRE(wait_until([&] { return kill_processes_of(first) > 0; }, 30s));
  const std::string second = resubmitted(dir, id, first, 90s);
  REQUIRE_FALSE(second.empty());
  CHECK_THAT(events_of(d, id), Catch::Contains("requeued after its process crashed"));
  REQUIRE(wait_until([&] { return past_its_checkpoint(d, id); }, 60s));  // the resumed run, not the samples kept
  REQUIRE(wait_until([&] { return kill_processes_of(second) > 0; }, 30s));
  REQUIRE(wait_for_status(d, id, "failed", 90s));
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  CHECK(result.at("error").at("code") == "worker_crashed");
  CHECK_THAT(result.at("error").at("message").get<std::string>(), Catch::Contains("its Slurm job " + second + " ended ("));
}

TEST_CASE("a job on the slurm executor runs through sbatch, shows in squeue, and stores the local executor's series",
          "[slurm]") {
  const json job = tiny_job(20.0);
  TempDir local_dir;
  Daemon local(local_dir.path());
  const std::string local_id = submit_and_finish(local, job, 120s);
  const std::string local_series = local.get("/v1/jobs/" + local_id + "/series?format=csv").body;

  TempDir dir;
  Daemon d(dir.path() / "data", slurm_args(dir));
  std::string id;
  const std::string slurm_id = submit_to_slurm(d, dir, job, id);
  CHECK(wait_until([&] { return in_squeue(slurm_id, "RUNNING") || job_status(d, id).at("status") != "running"; }, 60s));
  CHECK(in_squeue(slurm_id, "RUNNING"));
  REQUIRE(wait_for_status(d, id, "succeeded", 120s));
  CHECK(d.get("/v1/jobs/" + id + "/series?format=csv").body == local_series);
  CHECK(stored_samples(d, id) == expected_samples(20.0));
}

TEST_CASE("a scancel from outside the daemon shows up as cancelled", "[slurm]") {
  TempDir dir;
  Daemon d(dir.path() / "data", slurm_args(dir));
  std::string id;
  const std::string slurm_id = submit_to_slurm(d, dir, tiny_job(40.0), id);
  REQUIRE(wait_until_running(d, id, 5, 60s));
  shell_output("scancel " + slurm_id);
  REQUIRE(wait_for_status(d, id, "cancelled", 60s));
  CHECK_FALSE(in_squeue(slurm_id, "RUNNING"));
}

TEST_CASE("a cancel through the API becomes a scancel of the job's Slurm job", "[slurm]") {
  TempDir dir;
  Daemon d(dir.path() / "data", slurm_args(dir));
  std::string id;
  const std::string slurm_id = submit_to_slurm(d, dir, tiny_job(40.0), id);
  REQUIRE(wait_until_running(d, id, 5, 60s));
  REQUIRE(d.post("/v1/jobs/" + id + "/cancel").status / 100 == 2);
  REQUIRE(wait_for_status(d, id, "cancelled", 60s));
  CHECK(wait_until([&] { return !in_squeue(slurm_id, "RUNNING"); }, 60s));
}

TEST_CASE("a daemon killed while its Slurm job runs follows the same Slurm job again at its next start, and stores the "
          "local executor's series",
          "[slurm]") {
  const json job = tiny_job(60.0, "reattach");
  TempDir local_dir;
  Daemon local(local_dir.path());
  const std::string local_id = submit_and_finish(local, job, 180s);
  const std::string local_series = local.get("/v1/jobs/" + local_id + "/series?format=csv").body;

  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5", "--max-attempts", "1"});
  std::string id, slurm_id;
  {
    Daemon first(dir.path() / "data", args);
    slurm_id = submit_to_slurm(first, dir, job, id);
    REQUIRE(wait_until([&] { return past_its_checkpoint(first, id); }, 60s));
    first.kill_hard();  // the Slurm job runs on without anyone reading its frames
  }
  Daemon d(dir.path() / "data", args);
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  CHECK(slurm_id_of(dir, id) == slurm_id);  // not submitted again
  const std::string events = events_of(d, id);
  INFO(events);
  CHECK_THAT(events, Catch::Contains("requeued to follow its Slurm job again"));
  CHECK_THAT(events, Catch::Contains("reattached to Slurm: job " + slurm_id));
  // --max-attempts 1: had the restart counted as a loss, the job would have failed at it.
  CHECK_THAT(events, !Catch::Contains("requeued after restart"));
  CHECK(stored_samples(d, id) == expected_samples(60.0));  // none lost, none twice
  CHECK(d.get("/v1/jobs/" + id + "/series?format=csv").body == local_series);
}

TEST_CASE("a job whose Slurm job finished while the daemon was down takes its result from the frames file", "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5"});
  std::string id, slurm_id;
  {
    Daemon first(dir.path() / "data", args);
    slurm_id = submit_to_slurm(first, dir, tiny_job(20.0), id);
    REQUIRE(wait_until([&] { return past_its_checkpoint(first, id); }, 60s));
    first.kill_hard();
  }
  REQUIRE(wait_until([&] { return shell_output("squeue -h -j " + slurm_id + " -o %T 2>/dev/null").empty(); }, 120s));
  Daemon d(dir.path() / "data", slurm_args(dir));
  REQUIRE(wait_for_status(d, id, "succeeded", 60s));
  CHECK(slurm_id_of(dir, id) == slurm_id);
  CHECK(stored_samples(d, id) == expected_samples(20.0));
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  CHECK(result.at("status") == "succeeded");
  CHECK(result.at("final").contains("taylor_D"));
}

TEST_CASE("a sweep's job array that outlives its daemon is followed again task by task, none submitted twice", "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5", "--max-attempts", "1"});
  // Twice the steps of the other tests' jobs, so that a child besides the first is still
  // unfinished when the first has passed a checkpoint (the one-node cluster runs two tasks at a
  // time): that one is then left as if its id had never been written down (one that had finished
  // would never be looked at again).
  json sweep = tiny_job(20.0, "array-reattach");
  sweep["time"]["dt"] = 0.001;
  sweep["sweep"] = {{"domain.grid", {12, 16, 20}}};
  std::vector<std::string> ids, slurm_ids(3);
  std::size_t victim = 0;
  {
    Daemon first(dir.path() / "data", args);
    const auto r = first.post("/v1/jobs", sweep.dump());
    REQUIRE(r.status == 201);
    ids = r.json().at("jobs").get<std::vector<std::string>>();
    REQUIRE(ids.size() == 3);
    REQUIRE(wait_until([&] {
      for (std::size_t i = 0; i < 3; ++i) slurm_ids[i] = slurm_id_of(dir, ids[i]);
      return std::none_of(slurm_ids.begin(), slurm_ids.end(), [](const std::string& s) { return s.empty(); });
    }, 60s));
    REQUIRE(wait_until([&] { return past_its_checkpoint(first, ids[0]); }, 60s));
    for (std::size_t i = 1; i < 3 && victim == 0; ++i)
      if (job_status(first, ids[i]).at("status") == "running") victim = i;
    first.kill_hard();
  }
  REQUIRE(victim > 0);
  // That child as if the daemon had died before it wrote its task's id down.
  const std::string array_name = job_name_in_squeue(slurm_ids[victim]);
  REQUIRE(array_name.rfind("ghostflow-sweep-", 0) == 0);
  const std::string task = slurm_ids[victim].substr(slurm_ids[victim].find('_') + 1);  // the order they joined in
  leave_as_if_died_right_after_sbatch(dir, ids[victim], array_name + " " + task);
  Daemon d(dir.path() / "data", args);
  INFO(d.log());
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("child " << ids[i]);
    REQUIRE(wait_for_status(d, ids[i], "succeeded", 180s));
    CHECK(slurm_id_of(dir, ids[i]) == slurm_ids[i]);
    CHECK(stored_samples(d, ids[i]) == expected_samples(20.0));
    CHECK_THAT(events_of(d, ids[i]), !Catch::Contains("requeued after restart"));
  }
}

TEST_CASE("a job followed again after its daemon died before any checkpoint keeps the snapshots its Slurm job wrote",
          "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0"});  // no checkpoint before the daemon dies
  json job = tiny_job(20.0, "snap");
  job["outputs"]["snapshots"] = {{"times", {0.0, 0.02}}};
  std::string id;
  {
    Daemon first(dir.path() / "data", args);
    submit_to_slurm(first, dir, job, id);
    REQUIRE(wait_until_running(first, id, 100, 60s));  // past both snapshot times
    first.kill_hard();
  }
  Daemon d(dir.path() / "data", args);
  REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  CHECK_THAT(events_of(d, id), Catch::Contains("reattached to Slurm"));
  const json list = d.get("/v1/jobs/" + id + "/snapshots").json();
  INFO(list.dump());
  REQUIRE(list.at("snapshots").size() == 2);
  for (const auto& s : list.at("snapshots")) CHECK(d.get(s.at("url").get<std::string>()).status == 200);
}

TEST_CASE("a daemon that dies --max-attempts times in a row while following a Slurm job stops following it and resubmits "
          "from the checkpoint",
          "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5", "--max-attempts", "2"});
  std::string id;
  const auto reattached = [&](const Daemon& d) {
    const std::string events = events_of(d, id);
    std::size_t n = 0;
    for (auto at = events.find("reattached to Slurm"); at != std::string::npos; at = events.find("reattached to Slurm", at + 1)) ++n;
    return n;
  };
  std::string first_slurm_id;
  {
    Daemon d(dir.path() / "data", args);
    first_slurm_id = submit_to_slurm(d, dir, tiny_job(60.0), id);  // 120 would leak past its volume bound
    REQUIRE(wait_until([&] { return past_its_checkpoint(d, id); }, 60s));
    d.kill_hard();
  }
  for (std::size_t follow = 1; follow <= 2; ++follow) {  // followed again twice, dying each time
    Daemon d(dir.path() / "data", args);
    REQUIRE(wait_until([&] { return reattached(d) == follow; }, 60s));
    d.kill_hard();
  }
  Daemon d(dir.path() / "data", args);
  INFO(d.log());
  const std::string resubmitted_as = resubmitted(dir, id, first_slurm_id, 90s);
  REQUIRE_FALSE(resubmitted_as.empty());
  CHECK_THAT(events_of(d, id), Catch::Contains("requeued after restart"));
  REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  CHECK(stored_samples(d, id) == expected_samples(60.0));
}

TEST_CASE("a daemon that dies between sbatch and writing the Slurm id down finds that Slurm job by its name at its next "
          "start, and submits no second one beside it",
          "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5", "--max-attempts", "1"});
  std::string id, slurm_id;
  {
    Daemon first(dir.path() / "data", args);
    slurm_id = submit_to_slurm(first, dir, tiny_job(60.0, "unrecorded"), id);
    REQUIRE(wait_until([&] { return past_its_checkpoint(first, id); }, 60s));
    first.kill_hard();
  }
  const std::string name = job_name_in_squeue(slurm_id);
  REQUIRE(name.rfind("ghostflow-" + id + "-", 0) == 0);  // the submission's own name
  leave_as_if_died_right_after_sbatch(dir, id, name);

  Daemon d(dir.path() / "data", args);
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  CHECK(slurm_id_of(dir, id) == slurm_id);
  const std::string events = events_of(d, id);
  INFO(events);
  CHECK_THAT(events, Catch::Contains("reattached to Slurm: job " + slurm_id));
  CHECK_THAT(events, !Catch::Contains("requeued after restart"));  // --max-attempts 1: a loss would have failed it
  CHECK_FALSE(std::filesystem::exists(dir.path() / "slurm" / id / "slurm_submitting"));
  CHECK(stored_samples(d, id) == expected_samples(60.0));
}

TEST_CASE("a submission mark whose name Slurm does not know is dropped, and the lost job is submitted again", "[slurm]") {
  TempDir dir;
  const auto args = slurm_args(dir, {"--checkpoint-every", "0.5", "--max-attempts", "2"});
  std::string id, slurm_id;
  {
    Daemon first(dir.path() / "data", args);
    slurm_id = submit_to_slurm(first, dir, tiny_job(20.0, "unknown-mark"), id);
    first.kill_hard();
  }
  shell_output("scancel " + slurm_id);
  REQUIRE(wait_until([&] { return shell_output("squeue -h -j " + slurm_id + " -o %T 2>/dev/null").empty(); }, 60s));
  leave_as_if_died_right_after_sbatch(dir, id, "ghostflow-" + id + "-0000000000000000");  // never submitted

  Daemon d(dir.path() / "data", args);
  INFO(d.log());
  const std::string again = resubmitted(dir, id, "", 90s);
  REQUIRE_FALSE(again.empty());
  CHECK(again != slurm_id);
  REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  CHECK_THAT(events_of(d, id), Catch::Contains("requeued after restart"));
  CHECK(stored_samples(d, id) == expected_samples(20.0));
}

namespace {

bool controller_answers() { return shell_output("scontrol ping 2>&1").find("is UP") != std::string::npos; }

// Stops slurmctld (slurmd and the jobs it runs go on), and starts it again when asked or at the
// latest when it goes out of scope, so that a failing check leaves the cluster as it found it.
class ControllerOutage {
 public:
  ControllerOutage() {
    shell_output("scontrol shutdown slurmctld 2>&1");
    down_ = wait_until([] { return !controller_answers(); }, 30s);
  }
  ~ControllerOutage() { end(); }
  bool down() const { return down_; }
  // Starts slurmctld again unless it answers (also when it took too long to stop).
  bool end() {
    down_ = false;
    if (!controller_answers()) shell_output("slurmctld -f \"$SLURM_CONF\" 2>&1");
    return wait_until(controller_answers, 60s);
  }

 private:
  bool down_ = false;
};

}  // namespace

TEST_CASE("a job waiting in Slurm's queue while slurmctld is down and back is neither lost nor submitted again",
          "[slurm]") {
  TempDir dir;
  // --begin: the job stays pending, its frames file empty, so the daemon can only ask scontrol.
  const auto args = slurm_args(dir, {"--max-attempts", "1", "--slurm-extra=--begin=now+60"});
  Daemon d(dir.path() / "data", args);
  std::string id;
  const std::string slurm_id = submit_to_slurm(d, dir, tiny_job(20.0, "controller-outage"), id);
  REQUIRE(wait_until([&] { return in_squeue(slurm_id, "PENDING"); }, 30s));
  {
    ControllerOutage outage;
    REQUIRE(outage.down());
    // Longer than scontrol's own retries (it gives up on an unreachable controller after about
    // 18 s here), so that the daemon's calls meanwhile fail rather than wait the outage out.
    std::this_thread::sleep_for(30s);
    CHECK(job_status(d, id).value("status", "") == "running");
    REQUIRE(outage.end());
  }
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  CHECK(slurm_id_of(dir, id) == slurm_id);
  const std::string events = events_of(d, id);
  INFO(events);
  CHECK_THAT(events, !Catch::Contains("requeued after"));
  CHECK(stored_samples(d, id) == expected_samples(20.0));
}

TEST_CASE("a daemon restarted with the local executor runs a job whose Slurm job it left, and names that Slurm job to "
          "cancel",
          "[slurm]") {
  TempDir dir;
  std::string id, slurm_id;
  {
    Daemon first(dir.path() / "data", slurm_args(dir, {"--slurm-extra=--begin=now+600"}));  // never starts here
    slurm_id = submit_to_slurm(first, dir, tiny_job(20.0, "left-on-slurm"), id);
    first.kill_hard();
  }
  Daemon d(dir.path() / "data");  // --executor local
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 120s));
  const std::string events = events_of(d, id);
  INFO(events);
  CHECK_THAT(events, Catch::Contains("left running on Slurm: its Slurm job " + slurm_id));
  CHECK_THAT(events, Catch::Contains("scancel " + slurm_id));
  CHECK(stored_samples(d, id) == expected_samples(20.0));
  CHECK(in_squeue(slurm_id, "PENDING"));  // left alone, as the event says
  shell_output("scancel " + slurm_id);
}

TEST_CASE("a daemon restarted with the local executor after dying between sbatch and hearing the id names the Slurm job "
          "by its submission name",
          "[slurm]") {
  TempDir dir;
  std::string id, slurm_id;
  {
    Daemon first(dir.path() / "data", slurm_args(dir, {"--slurm-extra=--begin=now+600"}));  // never starts here
    slurm_id = submit_to_slurm(first, dir, tiny_job(20.0, "unheard-on-slurm"), id);
    first.kill_hard();
  }
  {
    // The store as a daemon that died inside sbatch leaves it: the name written down, no id.
    ghostflow::server::Database db(dir.path() / "data" / "ghostflow.db");
    db.exec("DELETE FROM events WHERE event = 'submitted to Slurm' AND job_id = " + id);
  }
  const std::string name = job_name_in_squeue(slurm_id);
  REQUIRE(name.rfind("ghostflow-" + id + "-", 0) == 0);
  Daemon d(dir.path() / "data");  // --executor local
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 120s));
  const std::string events = events_of(d, id);
  INFO(events);
  CHECK_THAT(events, Catch::Contains("submitting to Slurm: name " + name));
  CHECK_THAT(events, Catch::Contains("left running on Slurm: its Slurm job named " + name));
  CHECK_THAT(events, Catch::Contains("scancel --name=" + name));
  CHECK(stored_samples(d, id) == expected_samples(20.0));
  REQUIRE(in_squeue(slurm_id, "PENDING"));  // left alone, as the event says
  shell_output("scancel --name=" + name);  // the advice works
  CHECK(wait_until([&] { return !in_squeue(slurm_id, "PENDING"); }, 30s));
}
