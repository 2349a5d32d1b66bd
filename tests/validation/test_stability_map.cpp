// A sample of the stability map's cells (ghostflow_stability_map prints them all): every cell ends
// as the service would end it, succeeded, failed with a diagnosis or refused for its step count,
// in bounded time and never with a non-finite stored value.
#include "stability_map.hpp"

#include <catch2/catch.hpp>

#include <iostream>

using namespace ghostflow::validation;
using ghostflow::sim::Integrator;
using ghostflow::sim::ShapeType;

namespace {

constexpr double map_end = 0.5;
constexpr long map_max_steps = 20000;

CellOutcome run(const MapCell& cell) {
  const CellOutcome out = run_cell(cell, map_end, map_max_steps, 2);
  std::cout << markdown_row(cell, out);
  INFO(out.message);
  CHECK(out.finite);
  CHECK(out.code != "internal_error");
  if (out.status == "failed") {
    CHECK((out.code == "numerical_instability" || out.code == "implicit_solve_failed"));
    CHECK_THAT(out.message, Catch::Contains("dt"));  // the diagnosis says what to change
  }
  return out;
}

}  // namespace

TEST_CASE("stability map: the red-cell modulus is refused explicitly and runs semi-implicitly with its area held",
          "[long][validation][stability_map]") {
  const CellOutcome explicit_step = run({ShapeType::spheroid, 8.3e4, 0.03, Integrator::euler});
  CHECK(explicit_step.status == "refused");
  CHECK(explicit_step.dt_limited_by == "stability");
  const CellOutcome implicit_step = run({ShapeType::spheroid, 8.3e4, 0.03, Integrator::semi_implicit});
  REQUIRE(implicit_step.status == "succeeded");
  // Set by accuracy (gamma_dot dt 0.001) or by what GMRES can solve, never by stability: far past
  // the explicit limit, which is about 1.6e-6 here.
  CHECK((implicit_step.dt_limited_by == "accuracy" || implicit_step.dt_limited_by == "solver"));
  CHECK(implicit_step.dt > 300 * 1.6e-6);
  CHECK(std::abs(implicit_step.area_change) < 5e-4);
}

TEST_CASE("stability map: moderate and soft cells of every shape and integrator end with a result or a diagnosis",
          "[long][validation][stability_map]") {
  for (const auto shape : {ShapeType::sphere, ShapeType::spheroid, ShapeType::biconcave})
    for (const auto integrator : {Integrator::euler, Integrator::rk2, Integrator::semi_implicit, Integrator::ros2}) {
      CHECK(run({shape, 100, 0.03, integrator}).status == "succeeded");
      const CellOutcome soft = run({shape, 10, 1.0, integrator});
      CHECK(soft.status != "refused");
    }
}

TEST_CASE("stability map: with inertia the explicit step runs where its limits allow and the rest is refused",
          "[long][validation][stability_map]") {
  for (const double re : {1.0, 10.0, 100.0}) {
    const CellOutcome soft = run({ShapeType::sphere, 10, 0.3, Integrator::euler, re});
    CHECK(soft.status == "succeeded");
    CHECK(run({ShapeType::sphere, 10, 0.3, Integrator::semi_implicit, re}).code == "incompatible_fields");
    CHECK(run({ShapeType::sphere, 8.3e4, 0.03, Integrator::euler, re}).status == "refused");
  }
}
