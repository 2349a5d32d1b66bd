// The normalised spec: every default filled in, physical inputs echoed beside what they gave, and
// read back as the same scene.
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"

#include "spec_test_jobs.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::test;
using ghostflow::spec::normalised_spec;
namespace sim = ghostflow::sim;

TEST_CASE("defaults are filled in and the normalised spec shows them", "[spec]") {
  const json job = minimal_job();
  const sim::Scene s = parse_job(job);
  CHECK(s.name == "job");
  CHECK(s.capsule().mesh.n == 36);
  CHECK(s.flow.driver == sim::Driver::force_planes);
  CHECK(s.flow.reynolds == 0);
  CHECK(s.domain.box == 4.0);
  CHECK(s.domain.grid == 32);
  CHECK(s.numerics.symbols == sim::Symbols::finite_difference);
  CHECK(s.numerics.kernel == sim::KernelType::cosine);
  CHECK(s.numerics.integrator == sim::Integrator::euler);
  CHECK(s.numerics.planning == sim::FftPlanning::measure);
  CHECK(s.numerics.threads == 1);
  CHECK(s.outputs.every == 0.01);
  CHECK(s.outputs.reference == sim::Reference::none);
  CHECK(s.outputs.series.empty());
  CHECK(s.outputs.histogram_times.empty());

  const json n = normalised_spec(s, job);
  CHECK(n["name"] == "job");
  CHECK(n["capsule"]["mesh"]["n"] == 36);
  CHECK(n["domain"]["grid"] == 32);
  CHECK(n["numerics"]["fft_planning"] == "measure");
  CHECK(n["outputs"]["series"] == json::array());
  CHECK(n["outputs"]["reference"] == "none");

  // The normalised spec is itself a job that means the same thing.
  const sim::Scene again = parse_job(n);
  CHECK(normalised_spec(again, n) == n);
}

TEST_CASE("a normalised spec with physical inputs reads back as the same scene", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"] = json::parse(R"({"law": "evans_skalak", "physical": {"viscosity_cP": 1.2,
      "shear_rate_per_s": 15, "radius_cm": 3.338e-4, "modulus_dyn_per_cm": 6e-3, "area_modulus_dyn_per_cm": 0.06,
      "bending_modulus_erg": 1.8e-12}})");
  const sim::Scene s = parse_job(job);
  const json n = normalised_spec(s, job);
  REQUIRE(n["capsule"]["membrane"].contains("physical"));  // echoed beside G
  CHECK_THROWS_AS(parse_job(n), SpecException);          // G and physical together
  const sim::Scene again = ghostflow::spec::parse_normalised(n);
  CHECK(again.capsule().membrane.G == s.capsule().membrane.G);
  CHECK(again.capsule().membrane.beta == s.capsule().membrane.beta);
  CHECK(again.capsule().membrane.bending.modulus == s.capsule().membrane.bending.modulus);
}
