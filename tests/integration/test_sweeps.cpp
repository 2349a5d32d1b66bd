// Sweeps end to end against the real daemon: one submission becomes child jobs sharing a sweep id,
// listed and tabulated together, with a Richardson error for each child of a refinement sweep;
// a bad child refuses the whole sweep (nothing stored); a sweep cancels as a whole.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

json dt_sweep(double end) {
  json job = tiny_job(end, "dt-study");
  job["sweep"] = {{"time.dt", {0.002, 0.001, 0.0005}}};
  return job;
}

bool wait_for_sweep(const Daemon& d, const std::string& id, std::chrono::milliseconds timeout) {
  return wait_until([&] { return d.get("/v1/sweeps/" + id).json().at("status") == "finished"; }, timeout);
}

long long total(const Daemon& d, const std::string& list) { return d.get(list).json().at("total"); }

}  // namespace

TEST_CASE("a time-step sweep runs as three jobs and tabulates their Richardson errors", "[integration][sweep]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--threads-per-job", "1"});

  json body = dt_sweep(0.1);
  body["priority"] = 7;  // the queue's business: every child gets it, no child's spec keeps it
  const auto r = d.post("/v1/jobs", body.dump());
  INFO(r.body);
  REQUIRE(r.status == 201);
  const std::string sweep_id = r.json().at("sweep_id");
  CHECK(r.header("Location") == "/v1/sweeps/" + sweep_id);
  REQUIRE(r.json().at("jobs").size() == 3);
  const std::string coarse_id = r.json()["jobs"][0], fine_id = r.json()["jobs"][2];

  const json child = job_status(d, coarse_id);
  CHECK(child.at("sweep_id") == sweep_id);
  CHECK(child.at("settings") == json{{"time.dt", 0.002}});
  CHECK(child.at("priority") == 7);

  REQUIRE(wait_for_sweep(d, sweep_id, 60s));
  const json sweep = d.get("/v1/sweeps/" + sweep_id).json();
  CHECK(sweep.at("counts").at("succeeded") == 3);
  CHECK(sweep.at("axes") == json::parse(R"([{"path": "time.dt", "values": [0.002, 0.001, 0.0005]}])"));
  REQUIRE(sweep.at("jobs").size() == 3);
  CHECK(sweep["jobs"][2].at("settings") == json{{"time.dt", 0.0005}});
  CHECK(total(d, "/v1/sweeps") == 1);
  // Listings page as the job list does: ?limit from 1 to 1000, ?offset from 0.
  const json past_end = d.get("/v1/sweeps?limit=1&offset=1").json();
  CHECK(past_end.at("total") == 1);
  CHECK(past_end.at("sweeps").empty());
  CHECK(d.get("/v1/sweeps?limit=1").json().at("sweeps").at(0).at("id") == sweep_id);
  const auto zero = d.get("/v1/sweeps?limit=0");
  CHECK(zero.status == 400);
  CHECK(zero.json().at("error").at("code") == "invalid_parameter");
  CHECK(d.get("/v1/sweeps?offset=-1").status == 400);

  const auto t = d.get("/v1/sweeps/" + sweep_id + "/table");
  REQUIRE(t.status == 200);
  const json table = t.json();
  INFO(table.dump(1));
  CHECK(table.at("refinement_axes") == json::array({"time.dt"}));
  REQUIRE(table.at("rows").size() == 3);
  for (const auto& row : table["rows"]) {
    CHECK(row.at("status") == "succeeded");
    CHECK(row.at("values").contains("taylor_D"));
    CHECK(row.at("accuracy").at("reference") == "richardson");
    CHECK(row.at("wall_s").get<double>() > 0);
  }
  CHECK(table.at("orders").at("time.dt").at("taylor_D").at("levels") == 3);
  // Forward Euler is first order: the finest step is closest to the extrapolated value.
  const double e_coarse = table["rows"][0]["accuracy"]["errors"]["taylor_D"];
  const double e_fine = table["rows"][2]["accuracy"]["errors"]["taylor_D"];
  CHECK(e_fine < e_coarse);

  // The child's own result now carries the comparison; linear theory stays its reference.
  const json result = d.get("/v1/jobs/" + fine_id + "/result").json();
  CHECK(result.at("accuracy").at("reference") == "linear_theory");
  bool has_richardson = false;
  for (const auto& c : result["accuracy"]["comparisons"])
    has_richardson = has_richardson || (c["reference"] == "richardson" && c["quantity"] == "taylor_D");
  CHECK(has_richardson);
}

TEST_CASE("a sweep with one invalid child is refused whole, naming the child, and nothing is stored",
          "[integration][sweep]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(0.1);
  job["sweep"] = {{"domain.grid", {16, 15}}};
  const auto r = d.post("/v1/jobs", job.dump());
  INFO(r.body);
  REQUIRE(r.status == 422);
  CHECK(r.json().at("error").at("path") == "/domain/grid");
  CHECK_THAT(r.json()["error"]["message"].get<std::string>(), Catch::Contains("domain.grid = 15"));

  json bad_axis = tiny_job(0.1);
  bad_axis["sweep"] = {{"time.dt", 0.001}};
  const auto r2 = d.post("/v1/jobs", bad_axis.dump());
  REQUIRE(r2.status == 422);
  CHECK(r2.json().at("error").at("path") == "/sweep/time.dt");

  // A path that would index an array (and resize it to fit) is refused before anything is built.
  json huge_index = tiny_job(0.1);
  huge_index["sweep"] = {{"outputs.series.300000000", {"taylor"}}};
  const auto r4 = d.post("/v1/jobs", huge_index.dump());
  REQUIRE(r4.status == 422);
  CHECK(r4.json().at("error").at("path") == "/sweep/outputs.series.300000000");

  json bad_priority = tiny_job(0.1);
  bad_priority["sweep"] = {{"time.dt", {0.002, 0.001}}};
  bad_priority["priority"] = "high";
  const auto r3 = d.post("/v1/jobs", bad_priority.dump());
  REQUIRE(r3.status == 422);
  CHECK(r3.json().at("error").at("path") == "/priority");

  CHECK(total(d, "/v1/jobs") == 0);
  CHECK(total(d, "/v1/sweeps") == 0);
  CHECK(d.get("/v1/sweeps/1").status == 404);
  CHECK(d.get("/v1/sweeps/1").json().at("error").at("code") == "unknown_sweep");
}

TEST_CASE("a sweep's dry run estimates every child and stores nothing", "[integration][sweep]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const auto r = d.post("/v1/jobs?dry_run=true", dt_sweep(0.1).dump());
  INFO(r.body);
  REQUIRE(r.status == 200);
  const json answer = r.json();
  REQUIRE(answer.at("children").size() == 3);
  CHECK(answer["children"][1].at("settings") == json{{"time.dt", 0.001}});
  CHECK(answer["children"][1].at("spec").at("time").at("dt") == 0.001);
  CHECK(answer.at("estimate").at("children") == 3);
  CHECK(answer.at("estimate").at("wall_s").get<double>() > 0);
  CHECK(total(d, "/v1/jobs") == 0);
}

TEST_CASE("cancelling a sweep cancels its queued children and stops the running one", "[integration][sweep]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--threads-per-job", "1"});
  const auto r = d.post("/v1/jobs", dt_sweep(50.0).dump());  // minutes each: still running when cancelled
  REQUIRE(r.status == 201);
  const std::string sweep_id = r.json().at("sweep_id");
  REQUIRE(wait_for_status(d, r.json()["jobs"][0], "running", 30s));

  const auto c = d.post("/v1/sweeps/" + sweep_id + "/cancel");
  INFO(c.body);
  REQUIRE(c.status == 200);
  CHECK(c.json().at("cancelled") == 2);
  CHECK(c.json().at("cancel_requested") == 1);
  REQUIRE(wait_for_sweep(d, sweep_id, 30s));
  const json sweep = d.get("/v1/sweeps/" + sweep_id).json();
  CHECK(sweep.at("counts").at("cancelled") == 3);
  const json table = d.get("/v1/sweeps/" + sweep_id + "/table").json();
  for (const auto& row : table["rows"]) CHECK_FALSE(row.contains("values"));
  CHECK(d.post("/v1/sweeps/99/cancel").status == 404);
}
