// The table of time integrators (common/sim/time/integrator_traits): every row complete, every name
// the spec's, and an integrator of a test's own, added through its row alone, seen by dt auto, the
// companion's order, the spec's names and the run.
#include "sim/time/integrator_traits.hpp"

#include "sim/run/companion_run.hpp"
#include "sim/run/simulation.hpp"
#include "sim/time/time_integrator.hpp"
#include "sim/time/time_step_choice.hpp"
#include "spec/enum_names.hpp"
#include "spec/job_spec.hpp"
#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace ghostflow::sim;

TEST_CASE("every integrator's row is complete and its name is the spec's", "[sim]") {
  std::set<std::string> names;
  for (const auto& row : integrator_table()) {
    INFO(row.name);
    CHECK(std::string(row.name).size() > 0);
    CHECK(names.insert(row.name).second);
    CHECK(row.order >= 1);
    CHECK(row.evaluations >= 1);
    CHECK(row.accuracy_cap > 0);
    CHECK(row.solve_shift >= 1);
    CHECK(std::string(row.step_name).size() > 0);
    REQUIRE(row.make != nullptr);
    CHECK(row.make(NumericsSpec{}) != nullptr);
    // A linearly implicit step linearises the Stokes mobility: Stokes only.
    if (row.linearly_implicit) CHECK(row.stokes_only);
    CHECK(&integrator_traits(row.id) == &row);
    CHECK(std::string(ghostflow::spec::name_of(row.id)) == row.name);
  }
  for (const char* builtin : {"euler", "rk2", "semi_implicit", "ros2"}) CHECK(names.count(builtin) == 1);
  CHECK_THROWS(integrator_traits(Integrator(77)));
}

TEST_CASE("an integrator added through its table row alone is seen by dt auto, the companion and the run", "[sim]") {
  // Heun's steps under another name, order and cap: what a new integrator would bring.
  const Integrator id = Integrator(42);
  add_integrator_row({id, "test_heun", 2, 2, false, 1.0, true, 0.02, "test Heun",
                      [](const NumericsSpec&) -> std::unique_ptr<TimeIntegrator> { return std::make_unique<Heun>(); }});
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.002, 0.008);
  sc.capsule().mesh.n = 8;
  sc.numerics.integrator = id;
  // dt auto: its order takes the second-order fraction of the membrane time, its cap bounds it.
  CHECK(accuracy_time_step(sc) == Approx(std::min(1.0 * membrane_time_scale(sc), 0.02)));
  CHECK(formal_order(CompanionAxis::dt, id) == 2);
  CHECK_FALSE(linearly_implicit(id));
  CHECK(std::string(ghostflow::spec::name_of(id)) == "test_heun");
  // The run makes it from its row, and takes its steps.
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  CHECK(r.status == RunSummary::Status::succeeded);
  CHECK(r.steps == 4);
  // Stokes only, as its row says.
  sc.flow.reynolds = 1;
  MemorySink other;
  CHECK_THROWS(run_simulation(sc, other));
  CHECK_THROWS(add_integrator_row({id, "again", 1, 1, false, 1.0, false, 0.1, "again", nullptr}));
}
