// The checks across fields: the box against the capsules and the kernel, where capsules start, the
// name's alphabet, and a Navier-Stokes time step the advection cannot take; each refused at the
// path of the field to change.
#include "spec/job_checks.hpp"
#include "spec/job_spec.hpp"

#include "spec_test_jobs.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::test;
namespace sim = ghostflow::sim;

TEST_CASE("a box smaller than the capsule plus the kernel's reach names /domain/box", "[spec]") {
  json job = minimal_job();
  job["domain"] = {{"box", 2.2}, {"grid", 16}};  // sphere 2 + 4 x 2.2/16 = 2.55
  const auto errors = errors_of(job);
  const auto* e = error_at(errors, "/domain/box");
  REQUIRE(e);
  CHECK(e->code == "box_too_small");
  CHECK_THAT(e->message, Catch::Contains("2.2") && Catch::Contains("2.55"));

  // A 2:1 oblate spheroid of equal volume is 2 * 2^(1/3) = 2.52 wide: with 4h it needs
  // 2.87 of a box of 2.8 (h = 2.8/32), which a sphere (2.35) would fit in.
  job["capsule"]["shape"] = {{"type", "spheroid"}, {"aspect", 0.5}, {"reference_radius", "equal_volume"}};
  job["domain"] = {{"box", 2.8}, {"grid", 32}};
  CHECK(has_error(job, "/domain/box", "box_too_small"));
  job["domain"] = {{"box", 4.0}, {"grid", 32}};
  CHECK(errors_of(job).empty());

  // A box so large that h passes a: the kernel's 4h would span twice the capsule.
  job = minimal_job();
  job["domain"] = {{"box", 1e20}, {"grid", 16}};
  CHECK(has_error(job, "/domain/box", "out_of_range"));
  job["domain"] = {{"box", 16.0}, {"grid", 16}};  // h = a: the coarsest allowed
  CHECK(errors_of(job).empty());
}

TEST_CASE("a name is at most 100 bytes of letters, digits, space and . _ - + = , : ( )", "[spec]") {
  json job = minimal_job();
  job["name"] = "fig7 oblate_es-beta=60 (32^3), G:0.03";
  CHECK(has_error(job, "/name", "invalid_name"));  // '^' is not in the alphabet
  job["name"] = "fig7 oblate_es-beta=60 (32x32x32), G:0.03 +bending.v2";
  CHECK(errors_of(job).empty());
  for (const char* bad : {"../../etc/passwd", "a\"b", "<script>", "tab\there", "", "caf\xC3\xA9"}) {
    job["name"] = bad;
    INFO(bad);
    CHECK(has_error(job, "/name", "invalid_name"));
  }
  job["name"] = std::string(101, 'a');
  CHECK(has_error(job, "/name", "too_long"));
  job["name"] = std::string(100, 'a');
  CHECK(errors_of(job).empty());
}

TEST_CASE("capsules must not overlap at t = 0, periodic images included, nor reach the force planes", "[spec][capsules]") {
  json job = two_capsule_job();
  job["capsules"][1]["center"] = {0.5, 0, 0};  // 2 apart: two unit spheres touch
  const auto errors = errors_of(job);
  REQUIRE(error_at(errors, "/capsules/1/center"));
  CHECK(error_at(errors, "/capsules/1/center")->code == "overlapping_capsules");

  job = two_capsule_job();
  // 6.5 apart in a box of 8: their nearest images are 1.5 apart.
  job["capsules"][0]["center"] = {-3.25, 0, 0};
  job["capsules"][1]["center"] = {3.25, 0, 0};
  CHECK(has_error(job, "/capsules/1/center", "overlapping_capsules"));

  job = two_capsule_job();
  job["capsules"][1]["center"] = {1.5, 2.9, 0};  // reaches the top of the box, where the planes are
  CHECK(has_error(job, "/capsules/1/center", "out_of_range"));

  // x and z are periodic: a centre past the half box is refused, not wrapped.
  job = two_capsule_job();
  job["capsules"][1]["center"] = {1e15, 0, 0};
  CHECK(has_error(job, "/capsules/1/center", "out_of_range"));
  job["capsules"][1]["center"] = {0, 0, -4.5};
  CHECK(has_error(job, "/capsules/1/center", "out_of_range"));

  job = two_capsule_job();
  job["outputs"] = {{"series", {"taylor"}}, {"reference", "linear_theory"}};
  CHECK(has_error(job, "/outputs/reference", "incompatible_fields"));
}

TEST_CASE("a Navier-Stokes time step the explicit advection cannot take is refused at /time/dt", "[spec]") {
  json job = minimal_job();
  job["flow"] = {{"reynolds", 1000}};
  job["time"] = {{"dt", 0.01}, {"end", 0.5}};  // 2/(Re U^2) = 5e-4 for U = 2
  const auto errors = errors_of(job);
  REQUIRE(error_at(errors, "/time/dt"));
  CHECK(error_at(errors, "/time/dt")->code == "unstable_time_step");
  CHECK_THAT(error_at(errors, "/time/dt")->message, Catch::Contains("0.0005"));
  job["time"]["dt"] = 4e-4;
  CHECK(errors_of(job).empty());
}
