// A bounded load test on loopback: 100 clients poll job statuses and page through series while
// jobs run, as a lab's dashboards and scripts would. Every request must be answered, and
// correctly; the latencies are printed (p50, p99, max) for a human or a benchmark record, never
// asserted (CI machines are loaded). Not in the default suite: ctest label `load`.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

}  // namespace

TEST_CASE("100 clients polling and fetching series while jobs run are all answered (p50/p99 printed)", "[load]") {
  constexpr int clients = 100, rounds = 20;
  TempDir dir;
  // The per-client connection cap (32 by default) is for hostile clients; here all 100 come from
  // 127.0.0.1 on purpose.
  Daemon d(dir.path(), {"--workers", "1", "--max-connections-per-client", "256"});
  const std::string running = submit(d, tiny_job(60.0, "load-running"));
  const std::string queued = submit(d, tiny_job(0.5, "load-queued"));
  REQUIRE(wait_until_running(d, running, 50, 60s));

  std::mutex m;
  std::vector<double> latencies_ms;
  std::atomic<int> failures{0};
  std::string first_failure;
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c)
    threads.emplace_back([&, c] {
      long after_seq = -1;
      std::vector<double> mine;
      for (int r = 0; r < rounds; ++r) {
        // Alternate a status poll and the next page of the running job's series.
        const std::string target = (r + c) % 2 == 0 ? "/v1/jobs/" + ((r % 4 == 0) ? queued : running)
                                                    : "/v1/jobs/" + running + "/series?fields=taylor_D&limit=200&after_seq=" +
                                                          std::to_string(after_seq);
        const auto t0 = std::chrono::steady_clock::now();
        HttpResponse resp;
        try {
          resp = http_request(d.port(), "GET", target, "", 60.0);
        } catch (const std::exception& e) {
          resp.status = 0;
          resp.body = e.what();
        }
        mine.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        bool ok = resp.status == 200;
        if (ok && target.find("/series") != std::string::npos) {
          const json page = resp.json();
          if (page.contains("next_after_seq") && !page["next_after_seq"].is_null())
            after_seq = page["next_after_seq"].get<long>();
        }
        if (!ok && failures++ == 0) {
          std::lock_guard lock(m);
          first_failure = target + " -> " + std::to_string(resp.status) + " " + resp.body;
        }
      }
      std::lock_guard lock(m);
      latencies_ms.insert(latencies_ms.end(), mine.begin(), mine.end());
    });
  for (auto& t : threads) t.join();

  INFO(first_failure);
  CHECK(failures == 0);
  CHECK(latencies_ms.size() == std::size_t(clients * rounds));
  WARN(clients << " clients x " << rounds << " requests: p50 " << percentile(latencies_ms, 0.5) << " ms, p99 "
               << percentile(latencies_ms, 0.99) << " ms, max " << percentile(latencies_ms, 1.0) << " ms");
  // The jobs were not disturbed: the running one is still running or done, never failed.
  CHECK(job_status(d, running).at("status") != "failed");
  CHECK(d.get("/v1/health").status == 200);
}
