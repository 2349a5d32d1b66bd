// Long validation runs (ctest label `long`) of the paper's own scenes, loaded from
// schema/examples/paper/: the checkpoints of Figs 5 and 6 and Tables II-IV, each against the
// number the paper prints and within the spread its own refinement studies show. Each prints what
// it measured; the reproduction record (tests/tools/reproduce) tabulates all of them.
#include "sim/run/simulation.hpp"
#include "spec/job_spec.hpp"
#include "wire/final_values.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

using namespace ghostflow;

namespace {

struct Run {
  sim::RunSummary summary;
  sim::MemorySink sink;
  wire::FinalValues final;
};

// Runs schema/examples/paper/<stem>.json, optionally on another grid or to another end time.
Run run_example(const std::string& stem, int grid = 0, double end = 0) {
  std::ifstream in(std::string(GHOSTFLOW_SOURCE_DIR) + "/schema/examples/paper/" + stem + ".json");
  REQUIRE(in);
  sim::Scene scene = spec::parse_job(nlohmann::json::parse(in));
  if (grid > 0) scene.domain.grid = grid;
  if (end > 0) scene.time.end = end;
  scene.numerics.threads = 2;
  Run r;
  r.summary = sim::run_simulation(scene, r.sink);
  REQUIRE(r.summary.status == sim::RunSummary::Status::succeeded);
  r.final = wire::final_values(r.summary, r.sink);
  std::cout << stem << " on " << scene.domain.grid << "^3 to gd*t " << scene.time.end << ":";
  for (const auto& [k, v] : r.final.values) std::cout << " " << k << " " << v;
  std::cout << " (" << r.summary.wall_s << " s)\n";
  return r;
}

// The paper's 32^3-vs-64^3 spread of the steady D in Fig 6.
constexpr double fig6_spread = 0.031;

}  // namespace

TEST_CASE("Fig 6: the oblate neo-Hookean capsule's steady D on 64^3 is the paper's 0.3865 within its 3.1 % spread",
          "[long][validation][paper]") {
  const Run r = run_example("fig5_oblate_quadratic_G0.025");
  const double D = r.final.values.at("taylor_D");
  CHECK(std::abs(D - 0.3865) / 0.3865 < fig6_spread);
}

TEST_CASE("Fig 5: at G = 0.1 D(0.7) lies between the paper's immersed-boundary 0.45 and boundary-element 0.50",
          "[long][validation][paper]") {
  Run r = run_example("fig5_oblate_quadratic_G0.1");
  const auto D = wire::series_value_at(r.sink, "taylor_D", 0.7);
  REQUIRE(D);
  std::cout << "  D(0.7) = " << *D << " (paper IB 0.45, BEM 0.50)\n";
  CHECK(*D > 0.45 * (1 - fig6_spread));
  CHECK(*D < 0.50 * (1 + fig6_spread));
}

TEST_CASE("Table II at G = 0.5: the Evans-Skalak sphere's area and volume ratios as printed",
          "[long][validation][paper]") {
  const Run r = run_example("fig4_es_sphere_G0.5");
  // The paper prints 1.087 and 0.9986: ours agree to 1 % in area and 0.2 % in volume.
  CHECK(std::abs(1 + r.final.values.at("area_change") - 1.087) < 0.01);
  CHECK(std::abs(1 + r.final.values.at("volume_change") - 0.9986) < 0.002);
}

TEST_CASE("Tables III and IV on 32^3: a stiffer area modulus (beta 10 -> 100) changes area less and conserves it locally better",
          "[long][validation][paper]") {
  // Compared at gd*t = 2.5, before the ghosts flip over (they tumble: test_paper_checkpoints.cpp),
  // where both are in the same phase of their motion.
  const Run soft = run_example("fig7_oblate_es_beta10_64", 32, 2.5);
  const Run stiff = run_example("fig7_oblate_es_beta100_32", 0, 2.5);
  CHECK(stiff.final.values.at("area_change") < soft.final.values.at("area_change"));
  CHECK(stiff.final.values.at("strain_fraction_within_0.75pct") >
        soft.final.values.at("strain_fraction_within_0.75pct"));
  CHECK(stiff.final.values.at("taylor_D") < soft.final.values.at("taylor_D"));  // Fig 7a
}

TEST_CASE("the 2:1 oblate ghost tumbles at G = 0.03 on 64^3 too: not a coarse-grid artefact",
          "[long][validation][paper]") {
  const Run fine = run_example("fig7_oblate_es_beta10_64", 0, 10.0);
  REQUIRE(fine.summary.motion);
  std::cout << "  motion " << fine.summary.motion->regime << ", flips " << fine.summary.motion->flips << "\n";
  CHECK(fine.summary.motion->regime == "tumbling");
  CHECK_FALSE(fine.summary.tank_treading);
}
