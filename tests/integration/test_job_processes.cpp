// Each job runs in a process of its own: killing it (SIGKILL, as the OOM killer would) costs that
// job only; the daemon answers and the other jobs run on. A job lost that way resumes from its
// checkpoint, until --max-attempts losses make it fail with worker_crashed; a job that outgrows
// its address-space limit fails with out_of_memory.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <thread>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

// The pids of the job's processes so far, from its "process started" events, oldest first.
std::vector<int> process_ids(const Daemon& d, const std::string& id) {
  std::vector<int> pids;
  const json body = d.get("/v1/jobs/" + id + "/events").json();
  for (const auto& e : body.at("events"))
    if (e.at("event") == "process started") pids.push_back(std::stoi(e.at("detail").get<std::string>().substr(4)));
  return pids;
}

// Until the job runs in its `n`-th process and has stored `samples` samples since it started.
int wait_for_process(const Daemon& d, const std::string& id, std::size_t n, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto pids = process_ids(d, id);
    if (pids.size() >= n && job_status(d, id).at("status") == "running" && stored_samples(d, id) > 20) return pids[n - 1];
    std::this_thread::sleep_for(20ms);
  }
  return 0;
}

}  // namespace

TEST_CASE("a job process killed with SIGKILL costs its job one attempt, while the daemon and the other jobs run on",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "2", "--checkpoint-every", "0.2"});
  const double end = 30.0;
  const std::string victim = submit(d, tiny_job(end, "victim"));
  const int pid = wait_for_process(d, victim, 1, 60s);
  REQUIRE(pid > 0);
  REQUIRE(wait_until_running(d, victim, 200, 60s));
  // Killed only once it has a checkpoint to resume from: however fast the job runs.
  REQUIRE(wait_for_checkpoint(d, victim, 1, 60s));
  REQUIRE(::kill(pid, SIGKILL) == 0);

  // The daemon is unharmed: it answers, and runs a job beside the one it lost.
  CHECK(d.get("/v1/health").status == 200);
  const std::string bystander = submit_and_finish(d, tiny_job(0.1, "bystander"), 60s);
  CHECK(job_status(d, bystander).at("status") == "succeeded");

  // The victim ran again in a second process, from its checkpoint, and finished whole.
  INFO(d.log());
  REQUIRE(wait_for_status(d, victim, "succeeded", 120s));
  CHECK(process_ids(d, victim).size() == 2);
  const json s = d.get("/v1/jobs/" + victim + "/series?fields=taylor_D").json();
  REQUIRE(s.at("count") == expected_samples(end));
  for (long i = 0; i < s.at("count").get<long>(); ++i) REQUIRE(s["series"]["seq"][i] == i);
  const json result = d.get("/v1/jobs/" + victim + "/result").json();
  CHECK(result.at("runtime").contains("resumed_from"));
}

TEST_CASE("a job whose process is killed --max-attempts times fails with worker_crashed", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--max-attempts", "2"});
  const std::string id = submit(d, tiny_job(100.0, "crashes"));
  for (std::size_t attempt = 1; attempt <= 2; ++attempt) {
    const int pid = wait_for_process(d, id, attempt, 60s);
    REQUIRE(pid > 0);
    REQUIRE(::kill(pid, SIGKILL) == 0);
  }
  REQUIRE(wait_for_status(d, id, "failed", 30s));
  const json s = job_status(d, id);
  CHECK(s.at("error").at("code") == "worker_crashed");
  CHECK_THAT(s.at("error").at("message").get<std::string>(), Catch::Contains("signal 9"));
  CHECK(d.get("/v1/health").status == 200);
}

// Not in the AddressSanitizer build, whose job processes run without an address-space limit
// (ASan's shadow memory cannot live under one: job_process_command.cpp).
#if !defined(__SANITIZE_ADDRESS__)
TEST_CASE("a job that needs more than its process's address-space limit fails with out_of_memory, alone",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--job-memory-limit", "600M"});
  json big = tiny_job(0.01, "too-big");
  big["domain"]["grid"] = 256;  // ~0.8 GB of fluid arrays alone
  const std::string id = submit(d, big);
  REQUIRE(wait_for_status(d, id, "failed", 120s));
  const json s = job_status(d, id);
  CHECK(s.at("error").at("code") == "out_of_memory");
  // Only that job: the next one runs.
  const std::string small = submit_and_finish(d, tiny_job(0.05, "small"), 60s);
  CHECK(job_status(d, small).at("status") == "succeeded");
}
#endif

TEST_CASE("job processes share FFTW's wisdom through the data directory: the next job reads what the last one measured",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(0.02, "wisdom");
  job["numerics"]["fft_planning"] = "measure";  // ESTIMATE plans leave no wisdom
  submit_and_finish(d, job, 60s);
  // Saved after the result was sent: the file may appear just after the job ends.
  CHECK(wait_until([&] { return std::filesystem::exists(dir.path() / "fftw.wisdom"); }, 30s));
  const std::string before = d.log();
  submit_and_finish(d, job, 60s);
  const std::string second_job = d.log().substr(before.size());
  INFO(second_job);
  CHECK_THAT(second_job, Catch::Contains("fftw.wisdom loaded file=" + (dir.path() / "fftw.wisdom").string()));
}

TEST_CASE("a dry run prices a grid a job has succeeded on without its planning, until a start finds no wisdom file",
          "[integration]") {
  TempDir dir;
  json job = tiny_job(0.02, "priced");
  job["numerics"]["fft_planning"] = "measure";
  json other = job;
  other["domain"]["grid"] = 20;  // never run here
  const auto estimate_of = [](const Daemon& d, const json& j) {
    const auto r = d.post("/v1/jobs?dry_run=true", j.dump());
    REQUIRE(r.status == 200);
    return r.json().at("estimate");
  };
  double first_setup = 0;
  {
    Daemon d(dir.path(), {"--workers", "1"});
    const json first = estimate_of(d, job);
    CHECK(first.at("fft_plans_known") == false);
    first_setup = first.at("setup_s").get<double>();
    submit_and_finish(d, job, 60s);
    const json again = estimate_of(d, job);
    INFO(again.dump());
    CHECK(again.at("fft_plans_known") == true);
    // MEASURE planning afresh costs at least its 0.2 s floor; reading wisdom, about one solve.
    CHECK(again.at("setup_s").get<double>() < first_setup - 0.1);
    CHECK(estimate_of(d, other).at("fft_plans_known") == false);
    json patient = job;
    patient["numerics"]["fft_planning"] = "patient";  // MEASURE's wisdom does not serve it
    CHECK(estimate_of(d, patient).at("fft_plans_known") == false);
    json inertia = job;
    inertia["flow"]["reynolds"] = 0.1;  // Navier-Stokes plans its transforms in place: other plans
    CHECK(estimate_of(d, inertia).at("fft_plans_known") == false);
    // A job that fails records nothing: its plans may never have been made.
    json failing = other;
    failing["time"]["dt"] = 0.5;  // far past the explicit limit: fails within a few steps
    failing["outputs"]["every"] = 0.5;
    failing["time"]["end"] = 50.0;
    const std::string failed = submit(d, failing);
    REQUIRE(wait_for_status(d, failed, "failed", 60s));
    CHECK(estimate_of(d, other).at("fft_plans_known") == false);
    REQUIRE(d.stop() == 0);
  }
  REQUIRE(std::filesystem::exists(dir.path() / "fftw.wisdom"));
  {
    Daemon d(dir.path(), {"--workers", "1"});
    CHECK(estimate_of(d, job).at("fft_plans_known") == true);  // kept across starts
    REQUIRE(d.stop() == 0);
  }
  std::filesystem::remove(dir.path() / "fftw.wisdom");
  Daemon d(dir.path(), {"--workers", "1"});
  const json forgotten = estimate_of(d, job);
  CHECK(forgotten.at("fft_plans_known") == false);
  CHECK(forgotten.at("setup_s").get<double>() == Approx(first_setup).epsilon(1e-12));
}
