// Fair share on a real daemon: the queue takes users in turn at equal priority, a user at
// --max-running-per-user waits while another's job does, and a job past --max-job-wall stops
// after a checkpoint and fails with wall_time_exceeded, its outputs kept.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

double started_at(const Client& c, const std::string& id) {
  const json job = c.get("/v1/jobs/" + id).json();
  REQUIRE(job.contains("started_at"));
  return parse_iso8601(job.at("started_at"));
}

}  // namespace

TEST_CASE("one worker runs two users' jobs in turn, though one queued all of hers first", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const Client alice{d, create_token(dir.path(), "alice")};
  const Client bob{d, create_token(dir.path(), "bob")};
  // Alice's first job holds the worker while the rest are queued behind it.
  const std::string first = alice.submit(tiny_job(4, "a0"));
  REQUIRE(wait_until([&] { return alice.get("/v1/jobs/" + first).json().at("status") == "running"; }, 60s));
  std::vector<std::string> a = {alice.submit(tiny_job(0.02, "a1")), alice.submit(tiny_job(0.02, "a2"))};
  std::vector<std::string> b = {bob.submit(tiny_job(0.02, "b1")), bob.submit(tiny_job(0.02, "b2"))};
  for (const auto& id : a) REQUIRE(wait_until([&] { return alice.get("/v1/jobs/" + id).json().at("status") == "succeeded"; }, 120s));
  for (const auto& id : b) REQUIRE(wait_until([&] { return bob.get("/v1/jobs/" + id).json().at("status") == "succeeded"; }, 120s));
  // After a0: bob (not served yet), then alice, bob, alice: not alice's a1, a2 before bob's.
  std::vector<std::pair<double, std::string>> starts = {{started_at(alice, a[0]), "a1"}, {started_at(alice, a[1]), "a2"},
                                                        {started_at(bob, b[0]), "b1"}, {started_at(bob, b[1]), "b2"}};
  std::sort(starts.begin(), starts.end());
  std::string order;
  for (const auto& [t, name] : starts) order += name + " ";
  CHECK(order == "b1 a1 b2 a2 ");
}

TEST_CASE("a user holding --max-running-per-user workers gets no more while another user's job waits",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "2", "--max-running-per-user", "1"});
  const Client alice{d, create_token(dir.path(), "alice")};
  const Client bob{d, create_token(dir.path(), "bob")};
  const std::string a1 = alice.submit(tiny_job(20, "a1"));
  REQUIRE(wait_until([&] { return alice.get("/v1/jobs/" + a1).json().at("status") == "running"; }, 60s));
  // Nobody else waits: alice may take the idle worker.
  const std::string a2 = alice.submit(tiny_job(20, "a2"));
  REQUIRE(wait_until([&] { return alice.get("/v1/jobs/" + a2).json().at("status") == "running"; }, 60s));
  // Both workers are alice's; her next job and bob's wait. The first to be freed goes to bob.
  const std::string a3 = alice.submit(tiny_job(20, "a3"));
  const std::string b1 = bob.submit(tiny_job(0.02, "b1"));
  REQUIRE(alice.post("/v1/jobs/" + a1 + "/cancel").status / 100 == 2);
  REQUIRE(wait_until([&] { return bob.get("/v1/jobs/" + b1).json().at("status") == "succeeded"; }, 60s));
  // And then alice again, once bob has nothing left waiting.
  REQUIRE(wait_until([&] { return alice.get("/v1/jobs/" + a3).json().at("status") == "running"; }, 60s));
  CHECK(started_at(bob, b1) < started_at(alice, a3));
  const json me = alice.get("/v1/users/me").json();
  CHECK(me.at("fair_share").at("max_running") == 1);
  for (const auto& id : {a2, a3}) alice.post("/v1/jobs/" + id + "/cancel");
}

TEST_CASE("a job past --max-job-wall stops after a checkpoint and fails with wall_time_exceeded, outputs kept",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--max-job-wall", "1"});
  const std::string id = submit(d, tiny_job(400, "long"));
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "failed", 120s));
  const json job = job_status(d, id);
  CHECK(job.at("attempts") == 1);
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  const json& error = result.at("error");
  CHECK(error.at("code") == "wall_time_exceeded");
  CHECK(error.at("limit_s") == 1.0);
  CHECK(error.at("message").get<std::string>().find("--max-job-wall") != std::string::npos);
  // Stopped well before its end, with what it had computed stored.
  const long samples = stored_samples(d, id);
  CHECK(samples > 1);
  CHECK(samples < expected_samples(400));
  CHECK(error.at("step").get<long>() > 0);
  CHECK(d.log().find("job.wall_time_exceeded") != std::string::npos);
}
