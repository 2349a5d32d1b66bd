// A finished job's summary is its result without the series, histograms and profiles (its own and
// each capsule's): what sweep tables and the planner read, small whatever the run's length.
#include "migrated_store.hpp"
#include "store/job_store.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;
using json = nlohmann::json;

namespace {

json long_result(int samples) {
  json series = {{"t", json::array()}, {"taylor_D", json::array()}};
  for (int i = 0; i < samples; ++i) {
    series["t"].push_back(0.01 * i);
    series["taylor_D"].push_back(0.001 * i);
  }
  return {{"id", "1"},
          {"status", "succeeded"},
          {"final", {{"t", 1.0}, {"taylor_D", 0.1}}},
          {"accuracy", {{"reference", "linear_theory"}, {"errors", {{"taylor_D_final_rel", 0.01}}}}},
          {"series", series},
          {"histograms", json::array({{{"t", 1.0}}})},
          {"capsules", json::array({{{"final", {{"taylor_D", 0.1}}}, {"series", series}, {"profiles", json::array()}},
                                    {{"final", {{"taylor_D", 0.2}}}, {"series", series}}})}};
}

}  // namespace

TEST_CASE("a finished job's summary keeps its final values and accuracy and drops every series", "[store]") {
  MigratedStore db;
  JobStore store(db.path);
  const long long id = store.submit({"job", 0, "{}", "{}"});
  REQUIRE(store.claim_next("test"));
  const json result = long_result(5000);
  store.finish(id, JobStatus::succeeded, {}, "{}", std::nullopt, result.dump());

  const auto text = store.summary(id);
  REQUIRE(text);
  CHECK(text->size() * 50 < result.dump().size());
  const json summary = json::parse(*text);
  CHECK(summary.at("final") == result.at("final"));
  CHECK(summary.at("accuracy") == result.at("accuracy"));
  CHECK_FALSE(summary.contains("series"));
  CHECK_FALSE(summary.contains("histograms"));
  REQUIRE(summary.at("capsules").size() == 2);
  CHECK(summary["capsules"][1].at("final").at("taylor_D") == 0.2);
  for (const auto& c : summary["capsules"]) {
    CHECK_FALSE(c.contains("series"));
    CHECK_FALSE(c.contains("profiles"));
  }
  // The result itself is kept whole.
  CHECK(json::parse(*store.result(id)) == result);
}

TEST_CASE("a result that is not JSON has no summary, and does not fail the finish", "[store]") {
  MigratedStore db;
  JobStore store(db.path);
  const long long id = store.submit({"job", 0, "{}", "{}"});
  REQUIRE(store.claim_next("test"));
  store.finish(id, JobStatus::failed, {}, "{}", std::nullopt, "not json");
  CHECK(store.find(id)->status == JobStatus::failed);
  CHECK_FALSE(store.summary(id));
}

TEST_CASE("a job left running that nothing runs is cancelled in the store, with a result", "[store]") {
  MigratedStore db;
  JobStore store(db.path);
  const long long id = store.submit({"job", 0, "{}", "{}"});
  const long long queued = store.submit({"queued", 0, "{}", "{}"});
  REQUIRE(store.claim_next("test"));
  CHECK_FALSE(store.cancel_abandoned(queued, "{}", "{}"));  // not running
  CHECK(store.cancel_abandoned(id, R"({"code": "cancelled"})", R"({"status": "cancelled"})"));
  CHECK(store.find(id)->status == JobStatus::cancelled);
  CHECK(json::parse(*store.summary(id)).at("status") == "cancelled");
  CHECK_FALSE(store.cancel_abandoned(id, "{}", "{}"));  // once only
  CHECK(store.remove(id) == JobStore::RemoveOutcome::removed);
}
