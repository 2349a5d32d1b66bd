// The companion run of outputs.error_estimate: which sibling each axis gets (coarser by the stated
// ratio, inside the box and the explicit limit), the estimate's factor, and that a run with a
// companion reports it, counts its steps in the progress, while a run without one is untouched.
#include "sim/run/companion_run.hpp"

#include "test_scenes.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::sim;

namespace {

Scene small(CompanionAxis axis, int grid = 16) {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, grid, 0.002, 0.02);
  sc.numerics.threads = 1;
  sc.capsule().mesh.n = 6;
  sc.outputs.companion = axis;
  return sc;
}

}  // namespace

TEST_CASE("the grid companion halves the grid, or takes 2N/3 where N/2 leaves no room in the box", "[companion]") {
  const auto half = companion_sibling(small(CompanionAxis::grid, 32));
  REQUIRE(half);
  CHECK(half->scene.domain.grid == 16);
  CHECK(half->ratio == 2);
  CHECK(half->order == 1);
  CHECK(half->error_factor() == Approx(1.0));
  CHECK(half->scene.outputs.companion == CompanionAxis::none);
  // 16 -> 8 would put 4h = 2 next to the capsule's 2 in a box of 4: 16 -> 10.
  const auto two_thirds = companion_sibling(small(CompanionAxis::grid, 16));
  REQUIRE(two_thirds);
  CHECK(two_thirds->scene.domain.grid == 10);
  CHECK(two_thirds->ratio == Approx(1.6));
  std::string why;
  CHECK_FALSE(companion_sibling(small(CompanionAxis::grid, 8), &why));
  CHECK_THAT(why, Catch::Contains("no coarser grid"));
}

TEST_CASE("the mesh companion takes 2n/3 at second order, the dt companion doubles dt inside the explicit limit", "[companion]") {
  Scene mesh = small(CompanionAxis::mesh);
  mesh.capsule().mesh.n = 36;
  const auto m = companion_sibling(mesh);
  REQUIRE(m);
  CHECK(m->scene.capsule().mesh.n == 24);
  CHECK(m->order == 2);
  CHECK(m->error_factor() == Approx(1 / (1.5 * 1.5 - 1)));

  const auto coarser = companion_sibling(small(CompanionAxis::dt));  // dt 0.002, far inside the limit
  REQUIRE(coarser);
  CHECK_FALSE(coarser->finer);
  CHECK(coarser->scene.time.dt == Approx(0.004));

  Scene stiff = small(CompanionAxis::dt);
  stiff.time.dt = 0.7 * rule_of_thumb_explicit_limit(stiff);  // twice that would be past it
  stiff.time.end = 200 * stiff.time.dt;
  stiff.outputs.every = stiff.time.end;
  const auto finer = companion_sibling(stiff);
  REQUIRE(finer);
  CHECK(finer->finer);
  CHECK(finer->scene.time.dt == Approx(stiff.time.dt / 2));
  CHECK(finer->error_factor() == Approx(2.0));  // euler, r = 2: r^p/(r^p - 1)
}

TEST_CASE("a run with a companion reports it and counts its steps, one without is run alone", "[companion]") {
  MemorySink with_sink;
  const RunSummary with = run_simulation_reporting_errors(small(CompanionAxis::grid), with_sink);
  REQUIRE(with.status == RunSummary::Status::succeeded);
  REQUIRE(with.companion);
  CHECK(with.companion->summary.status == RunSummary::Status::succeeded);
  CHECK(with.companion->sibling.scene.domain.grid == 10);
  CHECK(with.companion->sink.samples.size() == 1);  // only the last sample is kept
  CHECK(with_sink.last_progress.step == 2 * with.steps);  // the companion's steps after the job's
  CHECK(with_sink.last_progress.steps_total == 2 * with.steps);

  MemorySink alone_sink;
  const RunSummary alone = run_simulation_reporting_errors(small(CompanionAxis::none), alone_sink);
  CHECK_FALSE(alone.companion);
  CHECK(alone_sink.last_progress.steps_total == alone.steps);
  CHECK(alone.work.fluid_solves == with.work.fluid_solves);
  REQUIRE(alone_sink.samples.size() == with_sink.samples.size());
  CHECK(alone_sink.samples.back().values == with_sink.samples.back().values);
}

TEST_CASE("cancelling during the companion cancels the job", "[companion]") {
  ghostflow::test::CancelAfter sink(12);  // the job has 10 steps: the companion is stopped after its second
  const RunSummary r = run_simulation_reporting_errors(small(CompanionAxis::grid), sink);
  CHECK(r.status == RunSummary::Status::cancelled);
  CHECK(r.error_code == "cancelled");
  REQUIRE(r.companion);
  CHECK(r.companion->summary.status == RunSummary::Status::cancelled);
}
