// What `ghostflow plan` prints of a plan, and the job `submit --tolerance` makes of its choice.
#include "plan_view.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::cli;
using json = nlohmann::json;

namespace {

json answer() {
  return json::parse(R"({
    "quantity": "taylor_D", "tolerance": 0.05, "considered": 10, "refused": 2,
    "choice": {"grid": 48, "mesh_n": 12, "integrator": "rk2", "dt": 0.0025, "dt_setting": "auto",
               "predicted_error": 0.0498, "run_time_s": 3.46, "companion_s": 0.74, "dominant_axis": "grid",
               "model": "fallback", "job": {"name": "j", "domain": {"grid": 48}, "outputs": {"series": ["taylor"]}}},
    "runner_ups": [{"grid": 48, "mesh_n": 18, "integrator": "euler", "dt": 0.0012, "dt_setting": 0.0012,
                    "predicted_error": 0.0493, "run_time_s": 4.0, "companion_s": 1.28, "dominant_axis": "grid",
                    "model": "data", "job": {}}],
    "model": {"form": "rel_error = C_h h", "grid": {"constant": 0.56, "observations": 0, "source": "fallback: x"}}
  })");
}

}  // namespace

TEST_CASE("the plan table lists the choice first, then the runner-ups", "[cli]") {
  const TextTable t = plan_table(answer());
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0][0] == "choice");
  CHECK(t.rows[0][1] == "48");
  CHECK(t.rows[0][4] == "auto (0.0025)");
  CHECK(t.rows[1][0] == "2");
  CHECK(t.rows[1][4] == "0.0012");
  CHECK_THAT(plan_text(answer()), Catch::Contains("grid: 0.56 (fallback: x, 0 observations)"));
}

TEST_CASE("submit --tolerance submits the choice with a companion along its dominant axis", "[cli]") {
  const json job = planned_job(answer(), 0.05, "taylor_D");
  CHECK(job.at("domain").at("grid") == 48);
  CHECK(job.at("outputs").at("series") == json::array({"taylor"}));
  CHECK(job.at("outputs").at("error_estimate") ==
        json({{"companion", "grid"}, {"tolerance", 0.05}, {"quantity", "taylor_D"}}));
}
