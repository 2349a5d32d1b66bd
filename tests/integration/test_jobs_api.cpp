// The job API end to end against the real daemon: submit, follow, result, series in both formats,
// histograms and profiles, listing, dry run, health and schema.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <fstream>

#include <filesystem>

#include <sstream>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

TEST_CASE("a submitted job is followed to success and its series reads the same in JSON, CSV and the result",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--threads-per-job", "1"});

  const auto r = d.post("/v1/jobs", tiny_job(0.2, "follow-me").dump());
  INFO(r.body);
  REQUIRE(r.status == 201);
  const std::string id = r.json().at("id");
  CHECK(r.header("Location") == "/v1/jobs/" + id);

  // Follow: every status seen is a legal one, and progress only moves forward.
  long last_step = -1;
  bool succeeded = wait_until(
      [&] {
        const json s = job_status(d, id);
        const std::string status = s.at("status");
        REQUIRE((status == "queued" || status == "running" || status == "succeeded"));
        const long step = s.at("progress").at("step");
        REQUIRE(step >= last_step);
        last_step = step;
        return status == "succeeded";
      },
      30s);
  INFO(d.log());
  REQUIRE(succeeded);

  const json s = job_status(d, id);
  CHECK(s.at("name") == "follow-me");
  CHECK(s.at("attempts") == 1);
  CHECK(s.at("progress").at("step") == 100);
  CHECK(s.at("progress").at("steps_total") == 100);
  CHECK(s.at("progress").at("fraction") == Approx(1.0));
  CHECK(s.at("progress").at("t") == Approx(0.2));
  CHECK(s.at("wall_s").get<double>() > 0);
  CHECK(s.contains("started_at"));
  CHECK(s.contains("finished_at"));
  CHECK_FALSE(s.contains("error"));

  const auto res = d.get("/v1/jobs/" + id + "/result");
  REQUIRE(res.status == 200);
  const json result = res.json();
  CHECK(result.at("id") == id);
  CHECK(result.at("status") == "succeeded");
  const json& rs = result.at("series");
  REQUIRE(rs.at("t").size() == std::size_t(expected_samples(0.2)));

  const auto js = d.get("/v1/jobs/" + id + "/series?fields=taylor_D,area_ratio&format=json");
  REQUIRE(js.status == 200);
  const json series = js.json();
  CHECK(series.at("columns") == json({"taylor_D", "area_ratio"}));
  REQUIRE(series.at("count") == expected_samples(0.2));
  const json& cols = series.at("series");
  CHECK_FALSE(cols.contains("volume_ratio"));
  for (long i = 0; i < expected_samples(0.2); ++i) {
    CHECK(cols.at("seq")[i] == i);
    CHECK(cols.at("t")[i] == rs.at("t")[i]);
    CHECK(cols.at("taylor_D")[i] == rs.at("taylor_D")[i]);
    CHECK(cols.at("area_ratio")[i] == rs.at("area_ratio")[i]);
  }

  const auto csv = d.get("/v1/jobs/" + id + "/series?fields=taylor_D,area_ratio&format=csv");
  REQUIRE(csv.status == 200);
  CHECK(csv.content_type.rfind("text/csv", 0) == 0);
  std::istringstream lines(csv.body);
  std::string line;
  std::getline(lines, line);
  CHECK(line == "seq,t,taylor_D,area_ratio");
  long rows = 0;
  while (std::getline(lines, line)) {
    long seq = 0;
    double t = 0, D = 0, area = 0;
    REQUIRE(std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf", &seq, &t, &D, &area) == 4);
    CHECK(seq == rows);
    // CSV numbers are written to round-trip: they are the JSON values exactly.
    CHECK(D == cols.at("taylor_D")[rows].get<double>());
    CHECK(area == cols.at("area_ratio")[rows].get<double>());
    ++rows;
  }
  CHECK(rows == expected_samples(0.2));

  const auto bad_field = d.get("/v1/jobs/" + id + "/series?fields=taylor_D,nope");
  CHECK(bad_field.status == 400);
  CHECK(bad_field.json().at("error").at("code") == "invalid_parameter");

  const auto events = d.get("/v1/jobs/" + id + "/events").json().at("events");
  REQUIRE(events.size() == 4);
  CHECK(events[0].at("event") == "submitted");
  CHECK(events[1].at("event") == "started");
  CHECK(events[2].at("event") == "process started");  // its job process, with the pid
  CHECK_THAT(events[2].at("detail").get<std::string>(), Catch::StartsWith("pid "));
  CHECK(events[3].at("event") == "succeeded");
}

TEST_CASE("histograms and profiles a job asks for are stored and served", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(0.2, "shapes");
  job["outputs"]["histograms"] = {{"times", {0.1, 0.2}}};
  job["outputs"]["profiles"] = {{"times", {0.0, 0.2}}};
  const std::string id = submit(d, job);
  REQUIRE(wait_for_status(d, id, "succeeded", 30s));

  const json h = d.get("/v1/jobs/" + id + "/histograms").json();
  REQUIRE(h.at("histograms").size() == 2);
  CHECK(h.at("histograms")[0].at("t") == Approx(0.1));
  CHECK(h.at("histograms")[1].at("t") == Approx(0.2));
  const json& h1 = h.at("histograms")[1];
  CHECK(h1.at("centres").size() == h1.at("weights").size());
  double total = 0;
  for (const auto& w : h1.at("weights")) total += w.get<double>();
  CHECK(total == Approx(1.0).epsilon(1e-9));  // each histogram's weights sum to 1

  const json p = d.get("/v1/jobs/" + id + "/profiles").json();
  REQUIRE(p.at("profiles").size() == 2);
  CHECK_FALSE(p.at("profiles")[1].at("loops").empty());
  CHECK(p.at("profiles")[1].at("loops")[0].size() > 3);

  // A job that asked for none has none.
  const std::string plain = submit(d, tiny_job(0.02, "plain"));
  REQUIRE(wait_for_status(d, plain, "succeeded", 30s));
  CHECK(d.get("/v1/jobs/" + plain + "/histograms").json().at("histograms").empty());
}

TEST_CASE("the job list filters by status, is newest first and pages with a total", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) ids.push_back(submit(d, tiny_job(0.02, "list-" + std::to_string(i))));
  for (const auto& id : ids) REQUIRE(wait_for_status(d, id, "succeeded", 30s));

  const json all = d.get("/v1/jobs").json();
  CHECK(all.at("total") == 3);
  REQUIRE(all.at("jobs").size() == 3);
  CHECK(all.at("jobs")[0].at("id") == ids[2]);
  CHECK(all.at("jobs")[2].at("id") == ids[0]);

  const json page = d.get("/v1/jobs?limit=1&offset=1").json();
  CHECK(page.at("total") == 3);
  REQUIRE(page.at("jobs").size() == 1);
  CHECK(page.at("jobs")[0].at("id") == ids[1]);

  CHECK(d.get("/v1/jobs?status=succeeded").json().at("total") == 3);
  CHECK(d.get("/v1/jobs?status=queued,running").json().at("total") == 0);
  CHECK(d.get("/v1/jobs?status=finished").status == 400);
  CHECK(d.get("/v1/jobs?limit=0").status == 400);
}

TEST_CASE("a dry run shows the warnings the scene alone gives, as the run's result would carry them", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  std::ifstream in(std::string(GHOSTFLOW_SOURCE_DIR) + "/schema/examples/oblate_red_cell_modulus.json");
  const json red_cell = json::parse(in);
  const json body = d.post("/v1/jobs?dry_run=true", red_cell.dump()).json();
  INFO(body.dump());
  REQUIRE(body.at("warnings").size() == 1);
  CHECK(body.at("warnings")[0].at("code") == "membrane_area_locking");
  CHECK(d.post("/v1/jobs?dry_run=true", tiny_job(0.02).dump()).json().at("warnings").empty());
  // A Navier-Stokes scene whose grid does not resolve its inertia.
  json fast = tiny_job(0.02);
  fast["flow"]["reynolds"] = 50;
  fast["time"]["dt"] = 0.0005;
  fast["outputs"]["every"] = 0.01;
  const json inertia = d.post("/v1/jobs?dry_run=true", fast.dump()).json();
  INFO(inertia.dump());
  bool unresolved = false;
  for (const auto& w : inertia.at("warnings")) unresolved = unresolved || w.at("code") == "unresolved_inertia";
  CHECK(unresolved);
}

TEST_CASE("a dry run returns the normalised spec and estimates without queueing anything", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--threads-per-job", "1"});
  json job = tiny_job(0.2, "dry");
  job["domain"]["grid"] = 32;
  const auto r = d.post("/v1/jobs?dry_run=true", job.dump());
  INFO(r.body);
  REQUIRE(r.status == 200);
  const json body = r.json();
  CHECK(body.at("dry_run") == true);
  CHECK(body.at("spec").at("numerics").at("threads") == 1);   // the daemon's --threads-per-job
  CHECK(body.at("spec").at("flow").at("driver") == "force_planes");  // a default, filled in
  const json& e = body.at("estimate");
  CHECK(e.at("steps") == 100);
  CHECK(e.at("nodes") == 6 * 8 * 8 + 2);
  // Stokes: three force and three velocity N x N x 2(N/2+1) arrays of doubles, and the planes.
  CHECK(e.at("fluid_bytes").get<long long>() == 6LL * 32 * 32 * 2 * 17 * 8 + 32 * 8);
  // The step-cost constants were measured on this machine at the daemon's first start, and kept.
  CHECK(e.at("constants").at("source").get<std::string>().rfind("calibrated ", 0) == 0);
  CHECK(e.at("constants").at("fluid_s_per_unit").get<double>() > 0);
  CHECK(e.at("constants").at("node_s").get<double>() > 0);
  CHECK(std::filesystem::exists(dir.path() / "cost_model.json"));
  CHECK(e.at("memory_bytes").get<long long>() > e.at("fluid_bytes").get<long long>());
  CHECK(e.at("run_time_s").get<double>() > 0);

  // Navier-Stokes keeps more arrays: the estimate says so.
  job["flow"]["reynolds"] = 0.1;
  const json ns = d.post("/v1/jobs?dry_run=true", job.dump()).json();
  CHECK(ns.at("estimate").at("fluid_bytes").get<long long>() > e.at("fluid_bytes").get<long long>());
  job["flow"]["reynolds"] = 0;

  // An implicit step solves a GMRES system each step: its estimate costs each step as a velocity
  // and the solve's products, more the further dt is past the explicit limit, and counts the
  // Krylov basis in the memory.
  job["numerics"]["integrator"] = "semi_implicit";
  const json si = d.post("/v1/jobs?dry_run=true", job.dump()).json();
  INFO(si.dump());
  CHECK(si.at("estimate").at("step_s").get<double>() >= 2 * e.at("step_s").get<double>());
  CHECK(si.at("estimate").at("mesh_bytes").get<long long>() >
        e.at("mesh_bytes").get<long long>() + 100LL * 3 * 8 * (6 * 8 * 8 + 2));
  const double G = job["capsule"]["membrane"]["G"].get<double>();
  job["capsule"]["membrane"]["G"] = G / 100;  // a 100 times shorter explicit limit at the same dt
  const json stiff = d.post("/v1/jobs?dry_run=true", job.dump()).json();
  INFO(stiff.dump());
  CHECK(stiff.at("estimate").at("step_s").get<double>() > 1.5 * si.at("estimate").at("step_s").get<double>());
  job["capsule"]["membrane"]["G"] = G;

  // An invalid job fails the dry run exactly as it would fail a submission.
  job["capsule"]["membrane"]["G"] = -1;
  CHECK(d.post("/v1/jobs?dry_run=true", job.dump()).status == 422);

  CHECK(d.get("/v1/jobs").json().at("total") == 0);
}

TEST_CASE("dt auto: the dry run gives the predicted step, the result the one the run took and why",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--threads-per-job", "1"});
  json job = tiny_job(0.1, "auto");
  job["time"]["dt"] = "auto";
  const json dry = d.post("/v1/jobs?dry_run=true", job.dump()).json();
  INFO(dry.dump());
  CHECK(dry.at("spec").at("time").at("dt") == "auto");
  const json& predicted = dry.at("time_step");
  CHECK(predicted.at("source") == "auto");
  CHECK(predicted.at("explicit_limit_source") == "rule_of_thumb");
  CHECK(dry.at("estimate").at("steps") == std::lround(0.1 / predicted.at("dt").get<double>()));

  const std::string id = submit(d, job);
  CHECK_FALSE(job_status(d, id).at("progress").contains("eta_s"));  // readable before it runs
  REQUIRE(wait_for_status(d, id, "succeeded", 30s));
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  const json& took = result.at("runtime").at("time_step");
  INFO(took.dump());
  CHECK(took.at("source") == "auto");
  CHECK(took.at("explicit_limit_source") == "power_iteration");
  CHECK(took.at("dt").get<double>() <= took.at("accuracy_limit").get<double>());
  CHECK(result.at("runtime").at("steps") == std::lround(0.1 / took.at("dt").get<double>()));
}

TEST_CASE("health reports the workers and the schema lists the documented fields", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "2", "--threads-per-job", "1"});
  const json h = d.get("/v1/health").json();
  CHECK(h.at("status") == "ok");
  CHECK(h.at("workers") == 2);
  CHECK(h.at("threads_per_job") == 1);
  CHECK(h.at("limits").at("max_grid") == 256);

  const json schema = d.get("/v1/schema").json();
  bool has_G = false, has_priority = false;
  for (const auto& f : schema.at("fields")) {
    has_G = has_G || f.at("path") == "/capsule/membrane/G";
    has_priority = has_priority || f.at("path") == "/priority";
  }
  CHECK(has_G);
  CHECK(has_priority);
}

TEST_CASE("a job of two capsules: its series per capsule, histograms saying whose, a capsules array", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json one = tiny_job(0.04);
  json job = {{"name", "pair"},
              {"capsules", {one["capsule"], one["capsule"]}},
              {"domain", {{"box", 8.0}, {"grid", 16}}},
              {"time", one["time"]},
              {"outputs", {{"every", 0.02}, {"series", {"taylor", "centroid"}}, {"histograms", {{"times", {0.04}}}}}}};
  job["capsules"][0]["center"] = {-2, 0, 0};
  job["capsules"][1]["center"] = {2, 0, 0};
  job["outputs"].erase("reference");
  const std::string id = submit(d, job);
  REQUIRE(wait_for_status(d, id, "succeeded", std::chrono::seconds(60)));

  const json s0 = d.get("/v1/jobs/" + id + "/series").json();
  const json s1 = d.get("/v1/jobs/" + id + "/series?capsule=1").json();
  CHECK(s0.at("capsule") == 0);
  CHECK(s1.at("capsule") == 1);
  CHECK(s1.at("columns") == json::array({"taylor_D", "centroid_x", "centroid_y", "centroid_z"}));
  // Capsule 1 started 4a further along the flow than capsule 0.
  CHECK(s1["series"]["centroid_x"][0].get<double>() - s0["series"]["centroid_x"][0].get<double>() ==
        Approx(4.0).margin(1e-6));
  CHECK(d.get("/v1/jobs/" + id + "/series?capsule=2").status == 400);
  const std::string csv = d.get("/v1/jobs/" + id + "/series?capsule=1&fields=centroid_x&format=csv").body;
  CHECK(csv.rfind("seq,t,centroid_x\n", 0) == 0);

  const json h = d.get("/v1/jobs/" + id + "/histograms").json().at("histograms");
  REQUIRE(h.size() == 2);
  CHECK(h[0].at("capsule") != h[1].at("capsule"));
  const json result = d.get("/v1/jobs/" + id + "/result").json();
  REQUIRE(result.at("capsules").size() == 2);
  CHECK(result["capsules"][1]["series"]["centroid_x"] == s1["series"]["centroid_x"]);
}
