// The example jobs of schema/examples as the spec layer sees them: every valid one is accepted,
// every invalid one (schema/examples/invalid/NAME.json) is refused with its first error at the
// JSON path, and with the code, that its sidecar NAME.expect.json names. (validate_schemas.py
// checks the same files against job.schema.json.)
#include "schema_files.hpp"
#include "spec/job_spec.hpp"
#include "spec/sweep.hpp"

#include <catch2/catch.hpp>

using ghostflow::spec::expand_sweep;
using ghostflow::spec::parse_job;
using ghostflow::spec::SpecException;
using ghostflow::test::job_files;
using ghostflow::test::load_json;
using ghostflow::test::source_path;

TEST_CASE("every valid example job is accepted by the spec layer", "[schema]") {
  const auto files = job_files(source_path("schema/examples"));
  CHECK(files.size() >= 6);
  for (const auto& f : files) {
    INFO(f.filename().string());
    std::string errors;
    try {
      // A sweep is valid when each of its children is (expand_sweep parses every one).
      const auto job = load_json(f);
      if (job.contains("sweep")) CHECK(expand_sweep(job).size() > 1);
      else parse_job(job);
    } catch (const SpecException& e) {
      errors = e.what();
    }
    CHECK(errors == "");
  }
}

TEST_CASE("every invalid example job is refused at the path its .expect.json names", "[schema]") {
  const auto files = job_files(source_path("schema/examples/invalid"));
  CHECK(files.size() >= 8);
  for (const auto& f : files) {
    INFO(f.filename().string());
    const auto expect_file = f.parent_path() / (f.stem().string() + ".expect.json");
    REQUIRE(std::filesystem::exists(expect_file));
    const auto expect = load_json(expect_file);
    try {
      parse_job(load_json(f));
      FAIL_CHECK("accepted; expected an error at " << expect["path"].get<std::string>());
    } catch (const SpecException& e) {
      INFO("errors:\n" << e.what());
      REQUIRE_FALSE(e.errors().empty());
      // The first error is the one the daemon's {"error": ...} and the CLI show.
      CHECK(e.errors().front().path == expect["path"].get<std::string>());
      CHECK(e.errors().front().code == expect["code"].get<std::string>());
    }
  }
}
