// A run stopped at a checkpoint and resumed from it must be the run that never stopped: the same
// samples after the stop, the same summary (motion, tank treading, linear-theory error), the same
// work counted. Within one process the FFT plans are the same, so "the same" is to round-off of
// the summation order at most; in practice bit for bit.
#include "sim/run/run_checkpoint.hpp"
#include "sim/run/simulation.hpp"

#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ghostflow::sim;

namespace {

// Keeps what it is sent, hands out one checkpoint at step `at` and then asks the run to stop, as
// a daemon's shutdown would.
class StopAtStep : public MemorySink {
 public:
  explicit StopAtStep(long at) : at_(at) {}
  bool checkpoint_due(bool stopping) override { return stopping || (!saved && last_progress.step == at_); }
  void on_checkpoint(const Checkpoint& c) override { saved = c; }
  bool cancel_requested() override { return saved.has_value(); }
  std::optional<Checkpoint> saved;

 private:
  long at_;
};

Scene checkpointed_scene() {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.002, 0.3);
  sc.capsule().mesh.n = 8;
  sc.capsule().shape = {ShapeType::spheroid, 0.5, 20.0};
  sc.outputs.series = {Observable::taylor, Observable::inclination, Observable::volume, Observable::membrane_phase};
  sc.outputs.histogram_times = {0.1, 0.25};
  sc.outputs.tank_treading = true;
  return sc;
}

void require_same_samples(const std::vector<Sample>& got, const std::vector<Sample>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    REQUIRE(got[i].t == Approx(want[i].t).margin(1e-12));
    REQUIRE(got[i].values.size() == want[i].values.size());
    for (const auto& [name, v] : want[i].values) {
      INFO(name << " at t = " << want[i].t);
      REQUIRE(got[i].values.at(name) == Approx(v).epsilon(1e-10).margin(1e-12));
    }
  }
}

// Runs `sc` once through, and once stopped at `stop_step` and resumed in a fresh run.
void check_resume_equals_uninterrupted(const Scene& sc, long stop_step) {
  MemorySink whole;
  const RunSummary uninterrupted = run_simulation(sc, whole);
  REQUIRE(uninterrupted.status == RunSummary::Status::succeeded);

  StopAtStep first(stop_step);
  const RunSummary stopped = run_simulation(sc, first);
  REQUIRE(stopped.status == RunSummary::Status::cancelled);
  REQUIRE(first.saved);
  CHECK(first.saved->step == stop_step);

  MemorySink rest;
  const RunSummary resumed = run_simulation(sc, rest, &*first.saved);
  REQUIRE(resumed.status == RunSummary::Status::succeeded);
  REQUIRE(resumed.resumed_from);
  CHECK(resumed.resumed_from->step == stop_step);

  std::vector<Sample> joined = first.samples;
  joined.insert(joined.end(), rest.samples.begin(), rest.samples.end());
  require_same_samples(joined, whole.samples);
  CHECK(first.histograms.size() + rest.histograms.size() == whole.histograms.size());

  CHECK(resumed.steps == uninterrupted.steps);
  CHECK(resumed.time_step.dt == uninterrupted.time_step.dt);
  CHECK(resumed.work.force_evaluations == uninterrupted.work.force_evaluations);
  CHECK(resumed.work.fluid_solves == uninterrupted.work.fluid_solves);
  CHECK(resumed.work.section_cuts == uninterrupted.work.section_cuts);
  REQUIRE(resumed.motion);
  REQUIRE(uninterrupted.motion);
  CHECK(resumed.motion->regime == uninterrupted.motion->regime);
  CHECK(resumed.motion->rotation_deg == Approx(uninterrupted.motion->rotation_deg).epsilon(1e-10));
  REQUIRE(resumed.motion->membrane_rotation_deg);
  CHECK(*resumed.motion->membrane_rotation_deg == Approx(*uninterrupted.motion->membrane_rotation_deg).epsilon(1e-10));
  CHECK(resumed.tank_treading.has_value() == uninterrupted.tank_treading.has_value());
  if (resumed.tank_treading) CHECK(resumed.tank_treading->period == Approx(uninterrupted.tank_treading->period).epsilon(1e-9));
  if (sc.numerics.integrator == Integrator::semi_implicit) {
    REQUIRE(resumed.implicit);
    CHECK(resumed.implicit->solves == uninterrupted.implicit->solves);
  }
}

}  // namespace

TEST_CASE("a run resumed from its checkpoint equals the uninterrupted run (Stokes, euler)", "[checkpoint]") {
  check_resume_equals_uninterrupted(checkpointed_scene(), 57);
}

TEST_CASE("a run resumed from its checkpoint equals the uninterrupted run (semi-implicit, auto dt)", "[checkpoint]") {
  Scene sc = checkpointed_scene();
  sc.numerics.integrator = Integrator::semi_implicit;
  sc.time.dt_auto = true;
  check_resume_equals_uninterrupted(sc, 20);
}

TEST_CASE("a run resumed from its checkpoint equals the uninterrupted run (Navier-Stokes, the fluid state kept)",
          "[checkpoint]") {
  Scene sc = checkpointed_scene();
  sc.flow.reynolds = 0.05;
  check_resume_equals_uninterrupted(sc, 40);
}

TEST_CASE("a checkpoint of another run, or bytes that are not one, are refused", "[checkpoint]") {
  const Scene sc = checkpointed_scene();
  StopAtStep first(5);
  run_simulation(sc, first);
  REQUIRE(first.saved);

  Scene finer = sc;
  finer.capsule().mesh.n = 10;
  MemorySink sink;
  CHECK_THROWS_WITH(run_simulation(finer, sink, &*first.saved), Catch::Contains("another run"));

  Checkpoint truncated = *first.saved;
  truncated.state.resize(truncated.state.size() / 2);
  CHECK_THROWS_WITH(run_simulation(sc, sink, &truncated), Catch::Contains("truncated"));

  Checkpoint garbage{5, 0.01, "not a checkpoint at all, just some bytes"};
  CHECK_THROWS(run_simulation(sc, sink, &garbage));
}

TEST_CASE("the state archive reads back what it wrote and refuses lengths past its end", "[checkpoint]") {
  StateWriter w;
  w.integer(-7);
  w.real(0.1);
  w.reals({1.5, -2.5});
  w.positions({Vec3(1, 2, 3)});
  w.text("abc");
  w.optional_real(std::nullopt);
  w.optional_real(4.0);
  StateReader r(w.bytes());
  CHECK(r.integer() == -7);
  CHECK(r.real() == 0.1);
  CHECK(r.reals() == std::vector<double>{1.5, -2.5});
  CHECK(r.positions().at(0) == Vec3(1, 2, 3));
  CHECK(r.text() == "abc");
  CHECK_FALSE(r.optional_real());
  CHECK(r.optional_real() == 4.0);
  CHECK_NOTHROW(r.expect_end());

  StateWriter huge;
  huge.integer(std::int64_t(1) << 60);  // a vector length no buffer holds
  StateReader bad(huge.bytes());
  CHECK_THROWS_WITH(bad.reals(), Catch::Contains("truncated"));
}

TEST_CASE("a pair resumed from its checkpoint reports the same closest approach as the uninterrupted run",
          "[checkpoint]") {
  // Two capsules 0.1 a apart, closer than h: the contact watch's closest approach and its
  // schedule of measures go through the checkpoint.
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.2, 16, 0.004, 0.3);
  sc.domain.box = 6.0;
  sc.capsule().mesh.n = 8;
  sc.capsules.push_back(sc.capsule());
  sc.capsules[0].center = {-1.05, 0.05, 0};
  sc.capsules[1].center = {1.05, -0.05, 0};
  sc.outputs.series = {Observable::taylor, Observable::centroid};
  MemorySink whole;
  const RunSummary uninterrupted = run_simulation(sc, whole);
  REQUIRE(uninterrupted.status == RunSummary::Status::succeeded);
  StopAtStep first(30);
  REQUIRE(run_simulation(sc, first).status == RunSummary::Status::cancelled);
  REQUIRE(first.saved);
  MemorySink rest;
  const RunSummary resumed = run_simulation(sc, rest, &*first.saved);
  REQUIRE(resumed.status == RunSummary::Status::succeeded);
  const auto contact_warning = [](const RunSummary& r) {
    for (const auto& w : r.warnings)
      if (w.code == "capsules_in_contact") return w.message;
    return std::string();
  };
  REQUIRE_FALSE(contact_warning(uninterrupted).empty());
  CHECK(contact_warning(resumed) == contact_warning(uninterrupted));
  std::vector<Sample> joined = first.samples;
  joined.insert(joined.end(), rest.samples.begin(), rest.samples.end());
  require_same_samples(joined, whole.samples);
}
