// The spec layer's verdicts that tests/schema/agreement_cases.json records (valid, or the path of
// the first error) hold: schema_agrees_with_spec.py then checks job.schema.json against the same
// verdicts, so that the two cannot drift apart unnoticed.
#include "schema_files.hpp"
#include "spec/job_spec.hpp"

#include <catch2/catch.hpp>

using ghostflow::spec::parse_job;
using ghostflow::spec::SpecException;
using ghostflow::test::load_json;
using ghostflow::test::source_path;

TEST_CASE("the spec layer gives each agreement case its recorded verdict", "[schema]") {
  const auto quick = load_json(source_path("schema/examples/quick.json"));
  const auto cases = load_json(source_path("tests/schema/agreement_cases.json"))["cases"];
  REQUIRE(cases.size() > 40);
  for (const auto& c : cases) {
    INFO(c["name"].get<std::string>());
    auto job = quick;
    job.merge_patch(c["patch"]);
    std::string first_path = "(accepted)";
    std::string all;
    try {
      parse_job(job);
    } catch (const SpecException& e) {
      first_path = e.errors().front().path;
      all = e.what();
    }
    INFO("errors:\n" << all);
    CHECK(first_path == (c["valid"].get<bool>() ? std::string("(accepted)") : c["path"].get<std::string>()));
  }
}
