// client-cli/job_view, progress_bar, job_table, result_summary: what `status`, `wait` and `list`
// print, from the daemon's status and result JSON (the progress read by wire/job_progress).
#include "job_table.hpp"
#include "job_view.hpp"
#include "progress_bar.hpp"
#include "result_summary.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::cli;
using json = nlohmann::json;

TEST_CASE("progress is read under the documented names, and a queued job's has none yet", "[cli][view]") {
  const json documented = json::parse(R"({"id": "3", "status": "running",
      "progress": {"step": 40, "steps_total": 100, "t": 0.08, "t_end": 0.2, "fraction": 0.4,
                   "steps_per_s": 2150.5, "eta_s": 0.03, "wall_s": 0.02}})");
  const auto p = job_progress(documented);
  CHECK(*p.t == 0.08);
  CHECK(*p.end == 0.2);
  CHECK(*p.fraction == 0.4);
  CHECK(*p.steps_per_s == 2150.5);
  CHECK(*p.eta_s == 0.03);

  // Before a rate is known there is none to show.
  const auto q = job_progress(json::parse(R"({"status": "running", "progress": {"t": 0.1, "t_end": 0.2, "fraction": 0.5}})"));
  CHECK(*q.t == 0.1);
  CHECK(*q.fraction == 0.5);
  CHECK_FALSE(q.steps_per_s);

  const auto none = job_progress(json::parse(R"({"status": "queued"})"));
  CHECK_FALSE(none.fraction);
  CHECK_FALSE(none.t);
}

TEST_CASE("ids, names and creation times read as the daemon writes them", "[cli][view]") {
  CHECK(job_id(json::parse(R"({"id": "12"})")) == "12");
  CHECK(job_created(json::parse(R"({"created_at": "2024-05-01T12:00:03Z"})")) == "2024-05-01 12:00:03");
  CHECK(is_final("succeeded"));
  CHECK(is_final("cancelled"));
  CHECK_FALSE(is_final("running"));
}

TEST_CASE("the progress line shows bar, percent, gd*t, rate and ETA", "[cli][view]") {
  ProgressView p;
  p.fraction = 0.5;
  p.t = 0.1;
  p.end = 0.2;
  p.steps_per_s = 2150;
  p.eta_s = 75;
  const std::string line = progress_line("running", p, 10);
  CHECK(line == "running  [#####-----]  50.0 %  gd*t 0.1/0.2  2.15e+03 steps/s  ETA 1:15");
  CHECK(progress_line("queued", ProgressView{}) == "queued");
}

TEST_CASE("while the companion runs the line names it, and the job's gd*t does not go back", "[cli][view]") {
  // The daemon's progress after the job's own 600 steps, 100 into its companion's 400.
  const auto p = job_progress(json::parse(
      R"({"status": "running", "progress": {"step": 700, "steps_total": 1000, "t": 1.0, "t_end": 1.0,
          "fraction": 0.7, "phase": "companion", "companion_t": 0.25}})"));
  REQUIRE(p.companion_t);
  const std::string line = progress_line("running", p, 10);
  CHECK(line == "running  [#######---]  70.0 %  companion gd*t 0.25/1");
}

TEST_CASE("list prints an aligned table and says when more jobs exist", "[cli][view]") {
  const json answer = json::parse(R"({"total": 3, "jobs": [
      {"id": "3", "name": "quick", "status": "running", "created_at": "2024-05-01T12:00:03Z",
       "progress": {"fraction": 0.42, "eta_s": 12}},
      {"id": "2", "name": "nh-sphere-G0.0125", "status": "succeeded", "created_at": "2024-05-01T11:00:00Z",
       "progress": {"fraction": 1.0}}]})");
  const std::string table = jobs_table(answer);
  INFO(table);
  CHECK_THAT(table, Catch::StartsWith("ID  NAME               STATUS     PROGRESS         CREATED\n"));
  CHECK_THAT(table, Catch::Contains("3   quick              running    42.0 % ETA 12 s  2024-05-01 12:00:03\n"));
  CHECK_THAT(table, Catch::Contains("jobs 1-2 of 3 (--offset 2 for more)"));
  CHECK(jobs_table(json::parse(R"({"jobs": [], "total": 0})")) == "no jobs\n");
}

TEST_CASE("the summary gives final D, the error against linear theory and the wall time", "[cli][view]") {
  const json result = json::parse(R"({"status": "succeeded",
      "series": {"t": [0, 0.1, 0.2], "taylor_D": [0, 0.007, 0.0123]},
      "reference": {"error": {"taylor_D_final_rel": 0.0021, "taylor_D_max_rel": 0.004}},
      "runtime": {"wall_s": 0.08, "steps": 100, "step_ms": 0.8}})");
  CHECK(result_summary(result) ==
        "succeeded: D = 0.0123 at gd*t = 0.2\n"
        "  vs linear theory: final 0.21 %, max 0.40 % (relative error of D)\n"
        "  wall time 0.08 s (100 steps, 0.8 ms/step)\n");

  const json failed = json::parse(R"({"status": "failed", "series": {"t": [0, 0.05], "taylor_D": [0, 0.1]},
      "error": {"code": "numerical_instability", "message": "inverted element", "step": 3, "t": 0.15},
      "runtime": {"steps": 2}})");
  CHECK(result_summary(failed) ==
        "failed: D = 0.1 at gd*t = 0.05\n"
        "  error: numerical_instability: inverted element (step 3, gd*t 0.15)\n");

  CHECK(status_summary(json::parse(R"({"status": "cancelled", "error": {"code": "cancelled", "message": "by request"}})")) ==
        "cancelled\n  error: cancelled: by request\n");
}
