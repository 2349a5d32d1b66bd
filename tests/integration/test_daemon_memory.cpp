// The daemon's own memory while 8 clients fetch a 256-child sweep's table and every child's result
// (each holding 20,000 samples): the table comes from the children's summaries (kept once the
// sweep has finished), a child's Richardson comparison is put into its result by SQLite, and the
// answers held for clients are bounded by --max-reply-memory. Measured from /proc as the peak
// resident memory above the idle daemon's; labelled long ([load]).
#include "job_helpers.hpp"

#include "store/job_store.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <thread>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;
namespace gs = ghostflow::server;

namespace {

// Resident memory of a process, in bytes (VmRSS of /proc/PID/status).
long long resident_bytes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6)) * 1024;
  return 0;
}

// A real finished job's result, with `samples` samples in its series.
json long_result(const std::filesystem::path& data, int samples) {
  Daemon d(data, {"--workers", "1"});
  const std::string id = submit_and_finish(d, tiny_job(0.02, "child"), 60s);
  json r = d.get("/v1/jobs/" + id + "/result").json();
  json series = {{"t", json::array()}};
  for (const char* c : {"taylor_D", "inclination_deg", "area_ratio", "volume_ratio"}) series[c] = json::array();
  for (int i = 0; i < samples; ++i) {
    series["t"].push_back(0.01 * i);
    for (const char* c : {"taylor_D", "inclination_deg", "area_ratio", "volume_ratio"}) series[c].push_back(0.1 + 1e-7 * i);
  }
  r["series"] = series;
  return r;
}

// A finished sweep of 64 G x 4 grids (a refinement axis: each child's result gets its Richardson
// comparison), every child with `result` as its own; returns the children's ids.
std::vector<long long> stored_sweep(const std::filesystem::path& data, const json& result, long long& sweep_id) {
  gs::JobStore store(data / "ghostflow.db", gs::Durability::normal);
  json gs_values = json::array(), grids = {16, 24, 32, 48};
  for (int k = 0; k < 64; ++k) gs_values.push_back(0.01 + 0.001 * k);
  const json axes = {{{"path", "capsule.membrane.G"}, {"values", gs_values}}, {{"path", "domain.grid"}, {"values", grids}}};
  std::vector<gs::NewChild> children;
  for (const auto& g : gs_values)
    for (const auto& n : grids)
      children.push_back({{"child", 0, result.at("spec").dump(), result.at("spec").dump()},
                          json{{"capsule.membrane.G", g}, {"domain.grid", n}}.dump()});
  const auto s = store.submit_sweep({"memory", "{}", axes.dump()}, children);
  sweep_id = s.id;
  const std::string text = result.dump();
  for (const long long id : s.job_ids) {
    REQUIRE(store.claim_next("fill")->id == id);
    store.finish(id, gs::JobStatus::succeeded, {}, "{}", std::nullopt, text);
  }
  return s.job_ids;
}

}  // namespace

TEST_CASE("8 clients fetching a 256-child sweep's table and results keep the daemon under 256 MiB above idle",
          "[load]") {
  TempDir dir;
  const json result = long_result(dir.path(), 20000);
  long long sweep = 0;
  const auto ids = stored_sweep(dir.path(), result, sweep);
  REQUIRE(ids.size() == 256);

  Daemon d(dir.path(), {"--workers", "1"});
  REQUIRE(d.get("/v1/health").status == 200);
  const long long idle = resident_bytes(d.pid());
  std::atomic<bool> fetching{true};
  long long peak = idle;
  std::thread probe([&] {
    while (fetching) {
      peak = std::max(peak, resident_bytes(d.pid()));
      std::this_thread::sleep_for(10ms);
    }
  });
  std::atomic<int> failures{0}, compared{0};
  std::atomic<long long> bytes{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < 8; ++c)
    clients.emplace_back([&, c] {
      for (int k = 0; k < 2; ++k) {
        const auto table = http_request(d.port(), "GET", "/v1/sweeps/" + std::to_string(sweep) + "/table", "", 120);
        if (table.status != 200) ++failures;
        bytes += (long long)table.body.size();
        // Each client every child's result, from its own starting point.
        for (std::size_t i = 0; i < ids.size(); ++i) {
          const long long id = ids[(i + std::size_t(c) * 32) % ids.size()];
          const auto r = http_request(d.port(), "GET", "/v1/jobs/" + std::to_string(id) + "/result", "", 120);
          if (r.status != 200) ++failures;
          if (r.body.find("\"richardson\"") != std::string::npos) ++compared;
          bytes += (long long)r.body.size();
        }
      }
    });
  for (auto& t : clients) t.join();
  fetching = false;
  probe.join();
  const double above_mib = double(peak - idle) / double(1 << 20);
  WARN("daemon resident: idle " << idle / (1 << 20) << " MiB, peak " << peak / (1 << 20) << " MiB (" << above_mib
                                << " MiB above idle) while 8 clients fetched " << bytes / (1 << 20) << " MiB");
  CHECK(failures == 0);
  CHECK(compared == 8 * 2 * 256);  // every child's result carried its Richardson comparison
  CHECK(above_mib < 256);
}
