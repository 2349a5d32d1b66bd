// A plan over a store of many long finished jobs, asked while a job runs, costs that job nothing:
// the planner reads results' summaries in batches outside any write transaction, so the running
// job's writes never wait on it; it ends succeeded, in one attempt, its seq contiguous. The
// default suite's store is small; the [load] one (label long) is the size that used to fail
// every running job: 200 finished jobs of 100,000 samples.
#include "job_helpers.hpp"

#include "store/job_store.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <thread>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;
namespace gs = ghostflow::server;

namespace {

// A real job with a grid companion, run once: the result every stored job is a copy of.
json companion_result(const std::filesystem::path& data) {
  Daemon d(data, {"--workers", "1"});
  json job = tiny_job(0.05, "with-companion");
  job["domain"]["grid"] = 24;
  job["outputs"]["reference"] = "none";
  job["outputs"]["error_estimate"] = {{"companion", "grid"}, {"tolerance", 0.5}};
  const std::string id = submit_and_finish(d, job, 120s);
  return d.get("/v1/jobs/" + id + "/result").json();
}

// `jobs` finished jobs in the store, each with `samples` samples of four values, as rows and in
// its result's series, and the companion's accuracy block that the planner learns from.
void fill_store(const std::filesystem::path& data, const json& result, int jobs, int samples) {
  gs::JobStore store(data / "ghostflow.db", gs::Durability::normal);
  json big = result;
  json series = {{"t", json::array()}};
  for (const char* column : {"taylor_D", "inclination_deg", "area_ratio", "volume_ratio"}) series[column] = json::array();
  gs::OutputBatch rows;
  for (int i = 0; i < samples; ++i) {
    const double t = 0.01 * i;
    series["t"].push_back(t);
    json values;
    for (const char* column : {"taylor_D", "inclination_deg", "area_ratio", "volume_ratio"}) {
      series[column].push_back(0.1 + 1e-7 * i);
      values[column] = 0.1 + 1e-7 * i;
    }
    rows.samples.push_back({i, t, values.dump()});
  }
  big["series"] = series;
  const std::string text = big.dump();
  for (int k = 0; k < jobs; ++k) {
    const long long id = store.submit({"stored", 0, result.at("spec").dump(), result.at("spec").dump()});
    REQUIRE(store.claim_next("fill")->id == id);
    store.finish(id, gs::JobStatus::succeeded, rows, "{}", std::nullopt, text);
  }
}

void plan_beside_a_running_job(int jobs, int samples) {
  TempDir dir;
  const json result = companion_result(dir.path());
  fill_store(dir.path(), result, jobs, samples);

  Daemon d(dir.path(), {"--workers", "1", "--checkpoint-every", "0.5"});
  const double end = 16;
  const std::string id = submit(d, tiny_job(end, "bystander"));
  REQUIRE(wait_until_running(d, id, 20, 60s));

  std::atomic<bool> planning{true};
  double slowest_health_s = 0;
  std::thread probe([&] {
    while (planning) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = d.get("/v1/health");
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (r.status == 200) slowest_health_s = std::max(slowest_health_s, s);
      std::this_thread::sleep_for(20ms);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  const auto plan = http_request(d.port(), "POST", "/v1/plan",
                                 json{{"job", tiny_job(0.05)}, {"tolerance", 0.2}}.dump(), 1200.0);
  const double plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  planning = false;
  probe.join();
  INFO(plan.body.substr(0, 2000));
  REQUIRE(plan.status == 200);
  // It learned from every stored job (and the one the result came from).
  CHECK(plan.json().at("model").at("grid").at("observations").get<int>() >= jobs);
  WARN("plan over " << jobs << " jobs of " << samples << " samples: " << plan_s
                    << " s; slowest /v1/health meanwhile: " << slowest_health_s * 1000 << " ms");

  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 300s));
  CHECK(job_status(d, id).at("attempts") == 1);
  for (const auto& e : d.get("/v1/jobs/" + id + "/events").json().at("events"))
    CHECK(e.at("event").get<std::string>().rfind("requeued", 0) != 0);
  const json series = d.get("/v1/jobs/" + id + "/series?limit=100000").json();
  CHECK(series.at("count") == expected_samples(end));
  CHECK(d.log().find("store.write_waiting") == std::string::npos);
}

}  // namespace

TEST_CASE("a plan over a store of finished jobs, asked while a job runs, leaves that job succeeded",
          "[integration][plan]") {
  plan_beside_a_running_job(24, 10000);
}

TEST_CASE("a plan over 200 finished jobs of 100,000 samples leaves a running job succeeded, in one attempt",
          "[load]") {
  plan_beside_a_running_job(200, 100000);
}
