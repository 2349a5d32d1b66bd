// The real `ghostflow` against a daemon with tokens: without GHOSTFLOW_TOKEN it is refused with a
// hint that names the variable and the command that makes a token; with one it works, and sees
// only its user's jobs.
#include "integration_support.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

using ghostflow::test::CliRun;
using ghostflow::test::Daemon;
using json = nlohmann::json;

namespace {

const std::string quick_job = GHOSTFLOW_SOURCE_DIR "/schema/examples/quick.json";

std::string said(const CliRun& r) { return "exit " + std::to_string(r.exit_code) + "\nout:\n" + r.out + "\nerr:\n" + r.err; }

}  // namespace

TEST_CASE("with tokens the CLI needs GHOSTFLOW_TOKEN, and says so", "[cli][integration][auth]") {
  Daemon d;
  const std::string alice = d.create_token("alice");
  const std::string bob = d.create_token("bob");
  REQUIRE(alice.rfind("gf_", 0) == 0);

  const CliRun refused = d.cli({"list"});
  INFO(said(refused));
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.find("HTTP 401") != std::string::npos);
  CHECK(refused.err.find("GHOSTFLOW_TOKEN") != std::string::npos);
  CHECK(refused.err.find("ghostflowd token create") != std::string::npos);

  const CliRun submitted = d.cli_with_token(alice, {"submit", quick_job});
  INFO(said(submitted));
  REQUIRE(submitted.exit_code == 0);
  const CliRun mine = d.cli_with_token(alice, {"list", "--json"});
  INFO(said(mine));
  REQUIRE(mine.exit_code == 0);
  CHECK(json::parse(mine.out).at("total") == 1);
  const CliRun theirs = d.cli_with_token(bob, {"list", "--json"});
  REQUIRE(theirs.exit_code == 0);
  CHECK(json::parse(theirs.out).at("total") == 0);

  const CliRun bad = d.cli_with_token("gf_has space", {"list"});
  INFO(said(bad));
  CHECK(bad.exit_code == 64);
  CHECK(bad.err.find("GHOSTFLOW_TOKEN") != std::string::npos);
}
