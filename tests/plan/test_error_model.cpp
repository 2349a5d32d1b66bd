// The planner's error model: each constant the geometric mean of its similar observations, the
// documented fallback without any, and "similar" as docs/accuracy.md defines it (an inflated membrane
// apart from a stress-free one).
#include "plan/error_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ghostflow::server;

TEST_CASE("without observations every constant is the documented fallback", "[plan]") {
  const ErrorModel m = fit_error_model({});
  CHECK(m.grid.constant == Approx(0.56));
  CHECK(m.grid.observations == 0);
  const PredictedError e = predict_error(m, 0.125, 36, 0.001, 0.15, 1);
  CHECK(e.grid == Approx(0.07));
  CHECK(e.source == "fallback");
  CHECK(e.dominant() == ErrorAxis::grid);
}

TEST_CASE("a constant is the geometric mean of its observations over their bases", "[plan]") {
  const std::vector<ErrorObservation> obs = {{ErrorAxis::grid, 0.125, 1, 0.02}, {ErrorAxis::grid, 0.25, 1, 0.16},
                                             {ErrorAxis::dt, 0.01, 2, 1e-4}};
  const ErrorModel m = fit_error_model(obs);
  CHECK(m.grid.constant == Approx(std::sqrt(0.16 * 0.64)));
  CHECK(m.grid.observations == 2);
  CHECK(m.dt2.constant == Approx(0.01));
  CHECK(m.dt1.observations == 0);  // a second-order observation says nothing of the first-order constant
  CHECK(predict_error(m, 0.1, 36, 0.01, 0.1, 2).source == "data+fallback");
}

TEST_CASE("similar scenes share shape, law and quantity, with Ca within a factor 2", "[plan]") {
  const SceneClass a{"sphere", "neo_hookean", 0.15, "taylor_D"};
  CHECK(similar(a, {"sphere", "neo_hookean", 0.3, "taylor_D"}));
  CHECK_FALSE(similar(a, {"sphere", "neo_hookean", 0.31, "taylor_D"}));
  CHECK_FALSE(similar(a, {"spheroid", "neo_hookean", 0.15, "taylor_D"}));
  CHECK_FALSE(similar(a, {"sphere", "evans_skalak", 0.15, "taylor_D"}));
  CHECK_FALSE(similar(a, {"sphere", "neo_hookean", 0.15, "inclination_deg"}));
}

TEST_CASE("an inflated membrane is a shape class of its own, per inflation", "[plan]") {
  CHECK(shape_class("sphere", 0) == "sphere");
  CHECK(shape_class("sphere", 0.05) == "sphere inflated 0.05");
  CHECK(shape_class("", 0.05).empty());
  const SceneClass stress_free{shape_class("sphere", 0), "neo_hookean", 0.15, "taylor_D"};
  const SceneClass inflated{shape_class("sphere", 0.05), "neo_hookean", 0.15, "taylor_D"};
  CHECK_FALSE(similar(stress_free, inflated));
  CHECK(similar(inflated, {shape_class("sphere", 0.05), "neo_hookean", 0.2, "taylor_D"}));
  CHECK_FALSE(similar(inflated, {shape_class("sphere", 0.1), "neo_hookean", 0.15, "taylor_D"}));
}
