// client-cli/sweep_view: what `ghostflow sweeps`, `ghostflow sweep` and `submit --wait` of a sweep
// print, from the daemon's sweep JSON.
#include "sweep_view.hpp"

#include <catch2/catch.hpp>

#include <regex>

using namespace ghostflow::cli;
using json = nlohmann::json;

namespace {

json sweep_fixture() {
  return json::parse(R"({"id": "3", "name": "refine", "created_at": "2026-12-15T20:00:00Z", "status": "running",
    "axes": [{"path": "time.dt", "values": [0.001, 0.0005]}, {"path": "domain.grid", "values": [32, 64]}],
    "counts": {"queued": 1, "running": 1, "succeeded": 1, "failed": 1, "cancelled": 0},
    "jobs": [
      {"id": "11", "status": "succeeded", "sweep_id": "3", "settings": {"domain.grid": 32, "time.dt": 0.001},
       "wall_s": 12.3, "progress": {"fraction": 1.0}},
      {"id": "12", "status": "running", "sweep_id": "3", "settings": {"domain.grid": 64, "time.dt": 0.001},
       "progress": {"fraction": 0.5, "eta_s": 12}},
      {"id": "13", "status": "failed", "sweep_id": "3", "settings": {"domain.grid": 32, "time.dt": 0.0005},
       "wall_s": 2, "error": {"code": "numerical_instability", "message": "inverted element"}},
      {"id": "14", "status": "queued", "sweep_id": "3", "settings": {"domain.grid": 64, "time.dt": 0.0005}}]})");
}

}  // namespace

TEST_CASE("counts come from the daemon, or from the jobs when it sent none", "[cli][sweep]") {
  json s = sweep_fixture();
  CHECK(counts_text(sweep_counts(s)) == "1 succeeded, 1 failed, 1 running, 1 queued");
  s["counts"] = {{"succeeded", 7}};
  CHECK(sweep_counts(s).total() == 7);
  s.erase("counts");
  const SweepCounts c = sweep_counts(s);
  CHECK(c.succeeded == 1);
  CHECK(c.failed == 1);
  CHECK(c.running == 1);
  CHECK(c.queued == 1);
  CHECK(counts_text(SweepCounts{}) == "no jobs");
}

TEST_CASE("a sweep is final when the daemon says finished or nothing is left to run", "[cli][sweep]") {
  json s = sweep_fixture();
  CHECK_FALSE(sweep_is_final(s));
  s["status"] = "finished";
  CHECK(sweep_is_final(s));
  s["status"] = "running";  // the summary lags: the counts already say it is over
  s["counts"] = {{"queued", 0}, {"running", 0}, {"succeeded", 3}, {"failed", 1}, {"cancelled", 0}};
  CHECK(sweep_is_final(s));
  s["counts"] = json::object();
  s["jobs"] = json::array();
  CHECK_FALSE(sweep_is_final(s));  // no children known: not yet
}

TEST_CASE("the children table has one column per swept path, in axis order", "[cli][sweep]") {
  const std::string table = sweep_jobs_table(sweep_fixture());
  INFO(table);
  CHECK_THAT(table, Catch::StartsWith("sweep 3 refine: running (1 succeeded, 1 failed, 1 running, 1 queued)\n"
                                      "ID  time.dt  domain.grid  STATUS     PROGRESS\n"));
  CHECK(std::regex_search(table, std::regex("\n11 +0\\.001 +32 +succeeded +12 s\n")));       // wall time once done
  CHECK(std::regex_search(table, std::regex("\n12 +0\\.001 +64 +running +50\\.0 % ETA 12 s\n")));
  CHECK(std::regex_search(table, std::regex("\n14 +0\\.0005 +64 +queued +-\n")));
  CHECK_THAT(table, Catch::EndsWith("job 13 failed: numerical_instability: inverted element\n"));
}

TEST_CASE("the sweeps list shows id, name, status, counts and creation", "[cli][sweep]") {
  json one = sweep_fixture();
  one.erase("jobs");
  const json answer = {{"sweeps", {one}}, {"total", 5}, {"limit", 1}, {"offset", 0}};
  const std::string table = sweeps_table(answer);
  INFO(table);
  CHECK_THAT(table, Catch::StartsWith("ID  NAME    STATUS   JOBS"));
  CHECK_THAT(table, Catch::Contains("3   refine  running  1 succeeded, 1 failed, 1 running, 1 queued  2026-12-15 20:00:00\n"));
  CHECK_THAT(table, Catch::EndsWith("sweeps 1-1 of 5 (--offset 1 for more)\n"));
  CHECK(sweeps_table(json::parse(R"({"sweeps": [], "total": 0})")) == "no sweeps\n");
  CHECK(sweeps_table(json::parse(R"({"sweeps": [], "total": 3})"), 10) == "no sweeps at this offset\n");
}

TEST_CASE("the progress of a sweep is the mean over its children, finished ones counting as done", "[cli][sweep]") {
  const SweepProgress p = sweep_progress(sweep_fixture());
  CHECK(p.status == "sweep 3: 1 succeeded, 1 failed, 1 running, 1 queued");
  REQUIRE(p.progress.fraction);
  CHECK(*p.progress.fraction == Approx((1 + 0.5 + 1 + 0) / 4.0));
}

TEST_CASE("cancelling a sweep reports both counts", "[cli][sweep]") {
  CHECK(sweep_cancel_text("3", json::parse(R"({"id": "3", "cancelled": 2, "cancel_requested": 1})")) ==
        "sweep 3: cancelled 2, cancel requested 1\n");
  CHECK(sweep_cancel_text("3", json::parse(R"({"id": "3", "cancelled": 0, "cancel_requested": 0})")) ==
        "sweep 3: nothing left to cancel\n");
}
