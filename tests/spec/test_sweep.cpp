#include "spec/sweep.hpp"

#include "spec/field_reader.hpp"
#include "spec/job_spec.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace ghostflow::spec;
using json = nlohmann::json;

namespace {
json quick() {
  std::ifstream in(std::string(GHOSTFLOW_SOURCE_DIR) + "/schema/examples/quick.json");
  return json::parse(in);
}

// The first error expand_sweep refuses `job` with; fails the test if it expands.
SpecError first_error(const json& job) {
  try {
    expand_sweep(job);
  } catch (const SpecException& e) {
    return e.errors().front();
  }
  FAIL("no error");
  return SpecError{};
}
}  // namespace

TEST_CASE("a sweep expands into the Cartesian product of its settings, first key slowest", "[spec][sweep]") {
  json job = quick();
  job["sweep"] = {{"domain.grid", {16, 32}}, {"time.dt", {0.002, 0.001, 0.0005}}};
  const auto children = expand_sweep(job);
  REQUIRE(children.size() == 6);
  CHECK(children[0].job["domain"]["grid"] == 16);
  CHECK(children[0].job["time"]["dt"] == 0.002);
  CHECK(children[1].job["time"]["dt"] == 0.001);
  CHECK(children[3].job["domain"]["grid"] == 32);
  CHECK(children[5].job["time"]["dt"] == 0.0005);
  for (const auto& c : children) {
    CHECK_FALSE(c.job.contains("sweep"));
    CHECK(c.settings.size() == 2);
    CHECK(c.job["capsule"] == job["capsule"]);  // everything not swept is the base job's
    CHECK_NOTHROW(parse_job(c.job));
  }
  CHECK(children[4].settings[0] == std::pair<std::string, json>{"domain.grid", 32});
}

TEST_CASE("a job without a sweep is its own only child", "[spec][sweep]") {
  const auto children = expand_sweep(quick());
  REQUIRE(children.size() == 1);
  CHECK(children[0].settings.empty());
  CHECK(children[0].job == quick());
}

TEST_CASE("a sweep may set fields the base job leaves to their defaults", "[spec][sweep]") {
  json job = quick();
  job["sweep"] = {{"numerics.kernel", {"cosine", "peskin4"}}};
  const auto children = expand_sweep(job);
  REQUIRE(children.size() == 2);
  CHECK(parse_job(children[1].job).numerics.kernel == ghostflow::sim::KernelType::peskin4);
}

TEST_CASE("bad sweeps are refused with the path of the sweep entry or of the child's field", "[spec][sweep]") {
  json job = quick();
  job["sweep"] = json::array();
  CHECK(first_error(job).path == "/sweep");
  job["sweep"] = {{"domain.grid", 32}};
  CHECK(first_error(job).path == "/sweep/domain.grid");
  job["sweep"] = {{"domain.grid", json::array()}};
  CHECK(first_error(job).code == "wrong_type");
  job["sweep"] = {{"domain/grid", {16}}};
  CHECK(first_error(job).code == "invalid_path");
  // A value that makes a child invalid: the child's field path, and the settings in the message.
  job["sweep"] = {{"domain.grid", {16, 17}}};
  const SpecError e = first_error(job);
  CHECK(e.path == "/domain/grid");
  CHECK(e.code == "odd_grid");
  CHECK(e.message.find("domain.grid = 17") != std::string::npos);
  // Too many children.
  job["sweep"] = {{"time.dt", json::array()}, {"domain.grid", json::array()}};
  for (int i = 0; i < 20; ++i) job["sweep"]["time.dt"].push_back(0.001 + 1e-5 * i);
  for (int i = 0; i < 20; ++i) job["sweep"]["domain.grid"].push_back(16 + 2 * i);
  CHECK(first_error(job).code == "too_many_children");
}

TEST_CASE("sweep paths name object fields only: no array indices, no scalars, no escapes", "[spec][sweep]") {
  const auto refused = [](const std::string& key) {
    json job = quick();
    job["sweep"] = {{key, {1}}};
    try {
      expand_sweep(job);
    } catch (const SpecException& e) {
      return e.errors().front().path == ghostflow::spec::child_path("/sweep", key) &&
             e.errors().front().code == "invalid_path";
    }
    return false;
  };
  CHECK(refused("outputs.series.300000000"));  // would resize the array to fit the index
  CHECK(refused("outputs.series.0"));
  CHECK(refused("time.dt.x"));                 // through a number
  CHECK(refused("a~b"));
  CHECK(refused("time..dt"));
  CHECK(refused("sweep.x"));
  // Past an object the job does not have (found by fuzz_job_parser: tests/fuzz/findings/).
  CHECK(refused("o.h.~"));
  CHECK(refused("o.h..t"));
  CHECK(refused("a.b.100000000"));
  // The key stands in the error's path as a JSON pointer token: '~' and '/' escaped.
  json job = quick();
  job["sweep"] = {{"a~b/c", {1}}};
  CHECK(first_error(job).path == "/sweep/a~0b~1c");
}

TEST_CASE("an axis that lists a value twice is refused: two identical children", "[spec][sweep]") {
  json job = quick();
  job["sweep"] = {{"domain.grid", {16, 24, 16.0}}};
  const SpecError e = first_error(job);
  CHECK(e.path == "/sweep/domain.grid");
  CHECK(e.code == "repeated_value");
  CHECK_THAT(e.message, Catch::Contains("16"));
  job["sweep"] = {{"domain.grid", {16, 24}}, {"time.dt", {0.001, 0.002}}};
  CHECK(expand_sweep(job).size() == 4);
}

TEST_CASE("many small axes cannot overflow the child count past its limit", "[spec][sweep]") {
  json job = quick();
  job["sweep"] = json::object();
  for (int i = 0; i < 64; ++i) job["sweep"]["numerics.axis" + std::to_string(i)] = {1, 2};  // 2^64 children
  CHECK(first_error(job).code == "too_many_children");
}

TEST_CASE("a sweep is refused at its first invalid child, later children are never built", "[spec][sweep]") {
  json job = quick();
  job["sweep"] = {{"domain.grid", {16, 17, 19, 21}}};
  try {
    expand_sweep(job);
    FAIL("expanded");
  } catch (const SpecException& e) {
    REQUIRE(e.errors().size() == 1);
    CHECK_THAT(e.errors()[0].message, Catch::Contains("domain.grid = 17"));
  }
}

TEST_CASE("a sweep plan builds child k on demand in the documented order", "[spec][sweep]") {
  json job = quick();
  job["sweep"] = {{"domain.grid", {16, 32}}, {"time.dt", {0.002, 0.001, 0.0005}}};
  const ghostflow::spec::SweepPlan plan(job);
  REQUIRE(plan.size() == 6);
  // Keys in alphabetical order, the first varying slowest.
  const auto c4 = plan.child(4);
  CHECK(c4.job["domain"]["grid"] == 32);
  CHECK(c4.job["time"]["dt"] == 0.001);
  CHECK_FALSE(c4.job.contains("sweep"));
  CHECK(ghostflow::spec::describe_settings(c4) == "domain.grid = 32, time.dt = 0.001");
  // A long value is cut in messages.
  json long_name = quick();
  long_name["sweep"] = {{"name", {std::string(500, 'n')}}};
  CHECK(ghostflow::spec::describe_settings(ghostflow::spec::SweepPlan(long_name).child(0)).size() < 100);
}

TEST_CASE("a sweep may not vary the priority: one for the whole sweep", "[spec]") {
  const json job = json::parse(R"({"name": "s", "sweep": {"priority": [0, 1000]}})");
  try {
    SweepPlan plan(job);
    FAIL("a sweep over the priority was accepted");
  } catch (const SpecException& e) {
    REQUIRE(!e.errors().empty());
    CHECK(e.errors()[0].path == "/sweep/priority");
    CHECK(e.errors()[0].code == "invalid_path");
  }
}
