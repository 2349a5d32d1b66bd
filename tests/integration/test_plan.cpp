// POST /v1/plan and the companion estimate end to end against the real daemon: a plan answers
// the cheapest admitted resolution within the tolerance and its runner-ups, never one over the
// daemon's limits; a tolerance nothing within the limits meets is 422 tolerance_unreachable with
// the best achievable; a job with a companion reports its estimate, and the plan's model learns
// from it.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

json plan_body(double tolerance) { return {{"job", tiny_job(0.05, "planned")}, {"tolerance", tolerance}}; }

}  // namespace

TEST_CASE("a plan answers the cheapest resolution within the tolerance and the runner-ups", "[integration][plan]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--max-grid", "64", "--max-mesh-n", "48"});
  const auto r = d.post("/v1/plan", plan_body(0.1).dump());
  INFO(r.body);
  REQUIRE(r.status == 200);
  const json plan = r.json();
  const json& choice = plan.at("choice");
  CHECK(choice.at("predicted_error").get<double>() <= 0.1);
  CHECK(choice.at("grid").get<int>() <= 64);
  CHECK(choice.at("mesh_n").get<int>() <= 48);
  CHECK(choice.at("model") == "fallback");  // a fresh daemon has observed nothing
  REQUIRE(plan.at("runner_ups").size() >= 2);
  for (const auto& c : plan["runner_ups"]) {
    CHECK(c.at("predicted_error").get<double>() <= 0.1);
    CHECK(c.at("run_time_s").get<double>() >= choice.at("run_time_s").get<double>());
    CHECK(c.at("grid").get<int>() <= 64);
  }
  CHECK(choice.at("job").at("domain").at("grid") == choice.at("grid"));
  // The n = 12 sphere's edges (0.13 a) are longer than h from 48^3 (0.083 a) on: never proposed there.
  CHECK(plan.at("under_resolved").get<int>() > 0);
  for (const json& c : {choice, plan["runner_ups"][0], plan["runner_ups"][1]})
    CHECK_FALSE((c.at("mesh_n") == 12 && c.at("grid").get<int>() >= 48));
}

TEST_CASE("a tolerance no resolution within the limits meets is 422 tolerance_unreachable", "[integration][plan]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--max-grid", "32", "--max-mesh-n", "24"});
  const auto r = d.post("/v1/plan", plan_body(1e-6).dump());
  INFO(r.body);
  REQUIRE(r.status == 422);
  CHECK(r.json().at("error").at("code") == "tolerance_unreachable");
  const json best = r.json().at("best_achievable");
  CHECK(best.at("grid") == 32);
  CHECK(best.at("predicted_error").get<double>() > 1e-6);
  CHECK(best.at("run_time_s").get<double>() > 0);

  const auto bad = d.post("/v1/plan", json{{"job", tiny_job(0.05)}, {"tolerance", 2}}.dump());
  CHECK(bad.status == 422);
  CHECK(bad.json().at("error").at("path") == "/tolerance");
  // The job's own errors are named where they stand in the plan's body.
  json bad_job = tiny_job(0.05);
  bad_job["capsule"]["membrane"]["G"] = -1;
  const auto wrong = d.post("/v1/plan", json{{"job", bad_job}, {"tolerance", 0.05}}.dump());
  CHECK(wrong.status == 422);
  CHECK(wrong.json().at("error").at("path") == "/job/capsule/membrane/G");
}

TEST_CASE("a job with a companion reports its estimated error, and the plan's model learns from it", "[integration][plan]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--threads-per-job", "1"});
  json job = tiny_job(0.05, "with-companion");
  job["domain"]["grid"] = 24;
  job["outputs"]["reference"] = "none";  // the companion is then the reference
  job["outputs"]["error_estimate"] = {{"companion", "grid"}, {"tolerance", 0.5}};
  const std::string id = submit_and_finish(d, job, 60s);
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  INFO(result.dump(1));
  const json& accuracy = result.at("accuracy");
  CHECK(accuracy.at("reference") == "companion");
  const json& companion = accuracy.at("companion");
  CHECK(companion.at("status") == "succeeded");
  CHECK(companion.at("grid") == 12);
  CHECK(companion.at("order") == 1);
  CHECK(companion.at("estimates").at("taylor_D").at("error").get<double>() >= 0);
  CHECK(accuracy.at("tolerance_reference") == "companion");
  CHECK(accuracy.contains("tolerance_met"));

  const auto r = d.post("/v1/plan", json{{"job", tiny_job(0.05)}, {"tolerance", 0.2}}.dump());
  INFO(r.body);
  REQUIRE(r.status == 200);
  CHECK(r.json().at("model").at("grid").at("observations").get<int>() >= 1);
  CHECK(r.json().at("model").at("grid").at("source") == "data");
}

TEST_CASE("a finished grid-refinement sweep teaches the plan's model its grid constant", "[integration][plan]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--threads-per-job", "1"});
  const auto before = d.post("/v1/plan", json{{"job", tiny_job(0.05)}, {"tolerance", 0.2}}.dump());
  REQUIRE(before.status == 200);
  CHECK(before.json().at("model").at("grid").at("observations") == 0);

  json sweep = tiny_job(0.05, "grid-study");
  sweep["outputs"]["reference"] = "none";
  sweep["sweep"] = {{"domain.grid", {12, 16, 24}}};
  const auto r = d.post("/v1/jobs", sweep.dump());
  REQUIRE(r.status == 201);
  const std::vector<std::string> ids = r.json().at("jobs");
  // While a child runs, the sweep teaches nothing yet; the plan still answers.
  for (const auto& id : ids) REQUIRE(wait_for_status(d, id, "succeeded", 60s));

  const json table = d.get("/v1/sweeps/" + r.json().at("sweep_id").get<std::string>() + "/table").json();
  int with_error = 0;
  for (const auto& row : table.at("rows"))
    if (row.contains("/accuracy/errors/taylor_D"_json_pointer) && row["accuracy"]["errors"]["taylor_D"].get<double>() > 0)
      ++with_error;
  REQUIRE(with_error >= 2);

  const auto after = d.post("/v1/plan", json{{"job", tiny_job(0.05)}, {"tolerance", 0.2}}.dump());
  INFO(after.body);
  REQUIRE(after.status == 200);
  const json grid = after.json().at("model").at("grid");  // a copy: after.json() is a temporary
  CHECK(grid.at("source") == "data");
  CHECK(grid.at("observations").get<int>() == with_error);  // one per child with a Richardson error
  // Read once: a second plan does not count the sweep again.
  const auto again = d.post("/v1/plan", json{{"job", tiny_job(0.05)}, {"tolerance", 0.2}}.dump());
  CHECK(again.json().at("model").at("grid").at("observations") == grid.at("observations"));
}
