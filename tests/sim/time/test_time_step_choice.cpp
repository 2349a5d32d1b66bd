// "dt": "auto": the step the engine picks is bounded by what it says bounds it (stability,
// accuracy, the linear solver, inertia), lands samples on steps, and is what the run takes.
#include "sim/time/time_step_choice.hpp"

#include "sim/time/inertia_limits.hpp"
#include "sim/run/simulation.hpp"
#include "sim/time/stable_dt_estimate.hpp"
#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ghostflow::sim;

namespace {

// The oblate-ghost regime of the stiff-membrane tables, small enough for the default suite.
Scene auto_scene(Integrator integrator, double beta) {
  Scene sc = ghostflow::test::sphere_scene(LawType::evans_skalak, 0.03, 16, 0.001, 0.1);
  sc.capsule().membrane.beta = beta;
  sc.capsule().mesh.n = 12;
  sc.numerics.integrator = integrator;
  sc.time.dt_auto = true;
  return sc;
}

bool samples_fall_on_steps(const TimeStepChoice& c, double every) {
  const double k = every / c.dt;
  return std::abs(k - std::round(k)) < 1e-9 * k;
}

}  // namespace

TEST_CASE("a job's own dt is kept as it is", "[time_step]") {
  const Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.0007, 0.1);
  const TimeStepChoice c = resolve_time_step(sc);
  CHECK(c.dt == 0.0007);
  CHECK_FALSE(c.automatic);
  CHECK(c.limited_by == "job");
  CHECK(c.explicit_limit == 0);
}

TEST_CASE("auto: an explicit step takes 0.8 of the power-iteration limit, shortened so that samples fall on steps",
          "[time_step]") {
  const Scene sc = auto_scene(Integrator::euler, 100);
  const TimeStepChoice c = resolve_time_step(sc);
  const double limit = estimate_stable_dt(sc).dt_max;
  INFO("dt " << c.dt << ", explicit limit " << c.explicit_limit << ", accuracy " << c.accuracy_limit);
  CHECK(c.automatic);
  CHECK(c.explicit_limit_source == "power_iteration");
  CHECK(c.explicit_limit == Approx(limit).epsilon(1e-12));
  CHECK(c.limited_by == "stability");
  CHECK(c.dt <= 0.8 * limit);
  CHECK(c.dt < c.accuracy_limit);
  CHECK(samples_fall_on_steps(c, sc.outputs.every));
  // The largest every/k below the bound: one k fewer would pass it.
  CHECK(sc.outputs.every / (std::round(sc.outputs.every / c.dt) - 1) > 0.8 * limit);

  // The admission's prediction uses the rule of thumb in place of the power iteration.
  const TimeStepChoice p = predict_time_step(sc);
  CHECK(p.explicit_limit_source == "rule_of_thumb");
  CHECK(p.explicit_limit == Approx(limit).epsilon(0.25));
}

TEST_CASE("auto: no step is longer than the run, so a short run takes at least one", "[time_step]") {
  Scene sc = auto_scene(Integrator::semi_implicit, 10);
  sc.time.end = 1e-4;  // shorter than every other bound, and than outputs.every (0.01)
  const TimeStepChoice c = predict_time_step(sc);
  INFO("dt " << c.dt << " limited by " << c.limited_by << ", accuracy " << c.accuracy_limit << ", solver "
             << c.solver_limit);
  CHECK(c.limited_by == "duration");
  CHECK(c.dt == sc.time.end);
  CHECK(std::lround(sc.time.end / c.dt) == 1);
}

TEST_CASE("auto: the run takes the step it chose and records why", "[time_step]") {
  Scene sc = auto_scene(Integrator::euler, 100);
  sc.time.dt = 1.0;  // what the spec layer's prediction would hold: the run must not take it
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  CHECK(r.time_step.automatic);
  CHECK(r.time_step.limited_by == "stability");
  CHECK(r.time_step.dt < 0.01);
  CHECK(r.steps == std::lround(sc.time.end / r.time_step.dt));
  CHECK(r.final_t == Approx(sc.time.end));
}

TEST_CASE("auto: a linearly implicit step on the red-cell modulus goes far past the explicit limit, up to what "
          "GMRES can solve", "[time_step]") {
  // A stiffer membrane (G = Ca = 0.003, so K / (eta gamma_dot a) = 2.8e7), whose explicit limit is short
  // enough that the solver's bound, not accuracy, sets the step.
  Scene sc = auto_scene(Integrator::semi_implicit, 8.3e4);
  sc.capsule().membrane.G = 0.003;
  const TimeStepChoice c = resolve_time_step(sc);
  INFO("dt " << c.dt << ", explicit limit " << c.explicit_limit << ", accuracy " << c.accuracy_limit);
  CHECK(c.limited_by == "solver");
  CHECK(c.solver_limit == Approx(1000 * c.explicit_limit));
  CHECK(c.dt <= c.solver_limit);
  CHECK(c.dt > 300 * c.explicit_limit);
  CHECK(samples_fall_on_steps(c, sc.outputs.every));
}

TEST_CASE("auto: accuracy is a fraction of the membrane's time scale, by the integrator's order", "[time_step]") {
  // Neo-Hookean: G_s = Eh/3, so tau = Ca = 3 G.
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.0002, 16, 0.001, 0.1);
  CHECK(membrane_time_scale(sc) == Approx(0.0006));
  sc.numerics.integrator = Integrator::euler;
  CHECK(accuracy_time_step(sc) == Approx(0.00015));
  sc.numerics.integrator = Integrator::semi_implicit;
  CHECK(accuracy_time_step(sc) == Approx(0.00015));
  sc.numerics.integrator = Integrator::ros2;
  CHECK(accuracy_time_step(sc) == Approx(0.0006));
  // A soft membrane: the caps that follow the deformation the shear drives take over, by
  // integrator.
  sc.capsule().membrane.G = 1;
  CHECK(accuracy_time_step(sc) == Approx(0.01));
  sc.numerics.integrator = Integrator::rk2;
  CHECK(accuracy_time_step(sc) == Approx(0.04));
  sc.numerics.integrator = Integrator::semi_implicit;
  CHECK(accuracy_time_step(sc) == Approx(0.001));
  sc.numerics.integrator = Integrator::euler;
  CHECK(accuracy_time_step(sc) == Approx(0.005));
  // Bending: its relaxation time eta a^3 / kappa = G / kb when that is the shorter one.
  sc.capsule().membrane.bending.modulus = 100;
  CHECK(membrane_time_scale(sc) == Approx(0.01));
}

TEST_CASE("auto: with inertia the explicit advection's limit bounds the step", "[time_step]") {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 32, 0.001, 0.1);
  sc.flow.reynolds = 1000;
  sc.time.dt_auto = true;
  const TimeStepChoice c = predict_time_step(sc);
  CHECK(c.limited_by == "inertia");
  CHECK(c.inertia_limit == Approx(inertia_limits(sc).dt_max()));
  CHECK(c.dt <= 0.8 * c.inertia_limit * (1 + 1e-12));
}

TEST_CASE("a global area penalty shortens the predicted explicit limit below its measured one", "[time_step]") {
  Scene sc = auto_scene(Integrator::euler, 100);
  const double local_only = rule_of_thumb_explicit_limit(sc);
  sc.capsule().membrane.global_area_modulus = 1e4;
  const double with_global = rule_of_thumb_explicit_limit(sc);
  CHECK(with_global < 0.1 * local_only);
  // The admission's prediction must not promise fewer steps than the run will take.
  const double measured = estimate_stable_dt(sc).dt_max;
  CHECK(with_global <= measured);
}
