// Jobs are never lost: a cancel stops a running job within a second and keeps what it produced; a
// crash (SIGKILL) mid-job requeues it on the next start, which (before its first checkpoint, due
// after 60 s by default) runs it again from t = 0 with no sample lost or duplicated; a clean
// shutdown (SIGTERM) queues it again for the next start. Resuming from checkpoints:
// test_checkpoint_resume.cpp.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

// seq 0, 1, ..., n-1 with the right t each: nothing missing, nothing twice.
void check_complete_series(const Daemon& d, const std::string& id, double end) {
  const json s = d.get("/v1/jobs/" + id + "/series?fields=taylor_D").json();
  const long expected = expected_samples(end);
  REQUIRE(s.at("count") == expected);
  const json& seq = s.at("series").at("seq");
  const json& t = s.at("series").at("t");
  for (long i = 0; i < expected; ++i) {
    REQUIRE(seq[i] == i);
    REQUIRE(t[i].get<double>() == Approx(0.01 * double(i)).margin(1e-9));
  }
}

std::vector<std::string> event_names(const Daemon& d, const std::string& id) {
  std::vector<std::string> names;
  const json body = d.get("/v1/jobs/" + id + "/events").json();  // named: the loop must not outlive it
  for (const auto& e : body.at("events")) names.push_back(e.at("event"));
  return names;
}

bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

TEST_CASE("cancelling a running job stops it mid-run and keeps its partial outputs", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string id = submit(d, tiny_job(100.0, "to-cancel"));  // 50,000 steps: tens of seconds
  REQUIRE(wait_until_running(d, id, 50, 20s));

  const auto t0 = std::chrono::steady_clock::now();
  const auto r = d.post("/v1/jobs/" + id + "/cancel");
  INFO(r.body);
  REQUIRE(r.status == 202);
  CHECK(r.json().at("cancel_requested") == true);
  // Asked again while it stops (202) or once it has (409): either way no second request is noted.
  const auto again = d.post("/v1/jobs/" + id + "/cancel");
  CHECK((again.status == 202 || again.status == 409));
  REQUIRE(wait_for_status(d, id, "cancelled", 30s));  // a bound for a hang, not a speed
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("cancel took " << elapsed << " s from request to status cancelled");

  // Stopped mid-run, at the step it names (how soon is for a benchmark, not a test on a loaded CI
  // machine).
  const json s = job_status(d, id);
  CHECK(s.at("error").at("code") == "cancelled");
  CHECK_THAT(s.at("error").at("message").get<std::string>(), Catch::StartsWith("cancelled at step "));
  CHECK(s.at("progress").at("fraction").get<double>() < 1.0);
  // The stored progress ends where the run did.
  const std::string message = s.at("error").at("message");
  CHECK(std::to_string(s.at("progress").at("step").get<long>()) == message.substr(std::string("cancelled at step ").size()));
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  CHECK(result.at("status") == "cancelled");
  // What it recorded before the cancel stays, in the store and in the result alike.
  const long kept = stored_samples(d, id);
  CHECK(kept >= 50);
  CHECK(long(result.at("series").at("t").size()) == kept);
  const auto events = event_names(d, id);
  CHECK(std::count(events.begin(), events.end(), "cancel requested") == 1);
}

TEST_CASE("a job running when the daemon is killed runs again after a restart, with every sample once",
          "[integration]") {
  TempDir dir;
  const double end = 20.0;  // 10,000 steps: a few seconds
  std::string id;
  long samples_before_crash = 0;
  {
    Daemon d(dir.path(), {"--workers", "1"});
    id = submit(d, tiny_job(end, "crash"));
    REQUIRE(wait_until_running(d, id, 100, 20s));
    samples_before_crash = stored_samples(d, id);
    d.kill_hard();
  }
  WARN("SIGKILL with " << samples_before_crash << " samples stored");
  REQUIRE(samples_before_crash < expected_samples(end));

  Daemon d(dir.path(), {"--workers", "1"});
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 60s));
  const json s = job_status(d, id);
  CHECK(s.at("attempts") == 2);
  check_complete_series(d, id, end);
  CHECK(d.get("/v1/jobs/" + id + "/result").json().at("series").at("t").size() == std::size_t(expected_samples(end)));
  const auto events = event_names(d, id);
  CHECK(has(events, "requeued after restart"));
  CHECK(events.back() == "succeeded");
}

TEST_CASE("SIGTERM stops the daemon cleanly and the interrupted job runs at the next start", "[integration]") {
  TempDir dir;
  const double end = 20.0;
  std::string id, done;
  {
    Daemon d(dir.path(), {"--workers", "1"});
    done = submit(d, tiny_job(0.02, "before"));
    REQUIRE(wait_for_status(d, done, "succeeded", 30s));
    id = submit(d, tiny_job(end, "interrupted"));
    REQUIRE(wait_until_running(d, id, 50, 20s));
    const auto t0 = std::chrono::steady_clock::now();
    CHECK(d.stop() == 0);
    WARN("shutdown took " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s");
  }
  CHECK_FALSE(std::filesystem::exists(dir.path() / "listen.addr"));

  Daemon d(dir.path(), {"--workers", "1"});
  // Finished jobs keep their results across the restart.
  CHECK(job_status(d, done).at("status") == "succeeded");
  CHECK(d.get("/v1/jobs/" + done + "/result").status == 200);
  REQUIRE(wait_for_status(d, id, "succeeded", 60s));
  check_complete_series(d, id, end);
  const auto events = event_names(d, id);
  CHECK(has(events, "interrupted by shutdown"));
  CHECK_FALSE(has(events, "requeued after restart"));  // it was queued, not left running
}

TEST_CASE("a second daemon on the same data directory refuses to start", "[integration]") {
  TempDir dir;
  Daemon first(dir.path(), {"--workers", "1"});
  CHECK_THROWS_WITH(Daemon(dir.path(), {"--workers", "1"}), Catch::Contains("another ghostflowd"));
  CHECK(first.get("/v1/health").status == 200);
}

TEST_CASE("a job lost to --max-attempts unclean stops fails with worker_crashed instead of running again",
          "[integration]") {
  TempDir dir;
  // Never ends on its own before it is killed: a tenth of quick.json's dt over 100 units.
  json job = tiny_job(100.0, "crash-loop");
  job["time"]["dt"] = 2e-4;
  std::string id;
  for (int stop = 1; stop <= 2; ++stop) {
    Daemon d(dir.path(), {"--workers", "1", "--max-attempts", "2"});
    if (stop == 1) id = submit(d, job);
    INFO(d.log());
    REQUIRE(wait_until_running(d, id, 1, 60s));
    CHECK(job_status(d, id).at("attempts") == stop);
    d.kill_hard();
  }
  Daemon d(dir.path(), {"--workers", "1", "--max-attempts", "2"});
  const json s = job_status(d, id);
  INFO(s.dump());
  CHECK(s.at("status") == "failed");
  CHECK(s.at("error").at("code") == "worker_crashed");
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  CHECK(result.at("status") == "failed");
  CHECK(result.at("error").at("code") == "worker_crashed");
  const auto events = event_names(d, id);
  CHECK(std::count(events.begin(), events.end(), std::string("requeued after restart")) == 1);
}
