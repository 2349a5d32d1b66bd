// The queue and its workers: many jobs at once all finish, never more than --workers run at the
// same time, and priorities order the queue (FIFO among equals).
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

TEST_CASE("ten jobs submitted at once all finish, with at most --workers running at a time", "[integration]") {
  TempDir dir;
  const int workers = 2;
  Daemon d(dir.path(), {"--workers", std::to_string(workers), "--threads-per-job", "1"});
  std::vector<std::string> ids;
  for (int i = 0; i < 10; ++i) ids.push_back(submit(d, tiny_job(0.3, "many-" + std::to_string(i))));

  int most_running_seen = 0;
  const bool all_done = wait_until(
      [&] {
        const json running = d.get("/v1/jobs?status=running").json();
        most_running_seen = std::max(most_running_seen, running.at("total").get<int>());
        return d.get("/v1/jobs?status=succeeded").json().at("total") == 10;
      },
      90s, 10ms);
  INFO(d.log());
  REQUIRE(all_done);
  CHECK(most_running_seen <= workers);

  // From the timestamps: the most runs that overlapped at any instant.
  std::vector<std::pair<double, int>> edges;  // (time, +1 start / -1 finish)
  for (const auto& id : ids) {
    const json s = job_status(d, id);
    CHECK(s.at("attempts") == 1);
    CHECK(stored_samples(d, id) == expected_samples(0.3));
    edges.emplace_back(parse_iso8601(s.at("started_at")), +1);
    edges.emplace_back(parse_iso8601(s.at("finished_at")), -1);
  }
  std::sort(edges.begin(), edges.end());  // at equal times a finish (-1) sorts before a start
  int now = 0, most = 0;
  for (const auto& [t, delta] : edges) most = std::max(most, now += delta);
  WARN("at most " << most << " jobs ran at once (polling saw " << most_running_seen << ")");
  CHECK(most <= workers);
  CHECK(most >= 1);
}

TEST_CASE("a higher priority runs first, and equal priorities run in submission order", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string blocker = submit(d, tiny_job(100.0, "blocker"));
  REQUIRE(wait_until_running(d, blocker, 1, 20s));

  const std::string low = submit(d, tiny_job(0.02, "low"));
  const std::string high_query = submit(d, tiny_job(0.02, "high-query"), "?priority=5");
  json body_priority = tiny_job(0.02, "high-body");
  body_priority["priority"] = 5;
  const std::string high_body = submit(d, body_priority);
  CHECK(job_status(d, high_query).at("priority") == 5);
  CHECK(job_status(d, high_body).at("priority") == 5);

  REQUIRE(d.post("/v1/jobs/" + blocker + "/cancel").status == 202);
  for (const auto& id : {low, high_query, high_body}) REQUIRE(wait_for_status(d, id, "succeeded", 30s));
  const auto started = [&](const std::string& id) { return parse_iso8601(job_status(d, id).at("started_at")); };
  CHECK(started(high_query) < started(high_body));
  CHECK(started(high_body) < started(low));
}

TEST_CASE("memory budgets: a job over --max-job-memory is refused, a queued job waits for the budget", "[integration]") {
  long long need_long = 0, need_short = 0;
  {
    TempDir dir;
    Daemon d(dir.path(), {"--workers", "1"});
    const auto estimate = [&](const json& job) {
      const auto dry = d.post("/v1/jobs?dry_run=true", job.dump());
      REQUIRE(dry.status == 200);
      return dry.json().at("estimate").at("memory_bytes").get<long long>();
    };
    need_long = estimate(tiny_job(100.0, "first"));
    need_short = estimate(tiny_job(0.04, "second"));
    REQUIRE(need_short > 0);
    REQUIRE(need_long > need_short);  // its outputs are longer
  }
  {
    TempDir dir;
    Daemon d(dir.path(), {"--workers", "1", "--max-job-memory", std::to_string(need_short - 1)});
    const auto r = d.post("/v1/jobs", tiny_job(0.04).dump());
    INFO(r.body);
    REQUIRE(r.status == 422);
    CHECK(r.json().at("error").at("code") == "limit_exceeded");
    CHECK(r.json().at("error").at("message").get<std::string>().find("--max-job-memory") != std::string::npos);
  }
  TempDir dir;
  // Room for the long job and half the short one: two workers, but one job at a time.
  Daemon d(dir.path(), {"--workers", "2", "--memory-budget", std::to_string(need_long + need_short / 2)});
  const std::string first = submit(d, tiny_job(100.0, "first"));
  REQUIRE(wait_until_running(d, first, 1, 20s));
  const std::string second = submit(d, tiny_job(0.04, "second"));
  // The second would find a worker but not the memory: it stays queued while the first runs.
  REQUIRE(wait_until_running(d, first, 5, 20s));
  CHECK(job_status(d, second).at("status") == "queued");
  CHECK(d.get("/v1/health").json().at("reserved_memory_bytes") == need_long);
  REQUIRE(d.post("/v1/jobs/" + first + "/cancel").status == 202);
  CHECK(wait_for_status(d, second, "succeeded", 30s));
}
