// The daemon accepts every example job of schema/examples and schema/examples/paper (as a dry
// run, so nothing is queued)
// and refuses each invalid one of schema/examples/invalid with 422 and the expected JSON path.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace ghostflow::test;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {
json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}
}  // namespace

TEST_CASE("the daemon accepts every example and refuses each invalid one with its path", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const fs::path examples = fs::path(GHOSTFLOW_SOURCE_DIR) / "schema" / "examples";
  int valid = 0, invalid = 0;
  for (const fs::path& folder : {examples, examples / "paper"})
    for (const auto& e : fs::directory_iterator(folder)) {
      if (e.path().extension() != ".json") continue;
      const auto r = d.post("/v1/jobs?dry_run=true", read_json(e.path()).dump());
      INFO(e.path().filename() << ": " << r.status << " " << r.body);
      CHECK(r.status == 200);
      ++valid;
    }
  for (const auto& e : fs::directory_iterator(examples / "invalid")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".json" || name.find(".expect.") != std::string::npos) continue;
    const json expect = read_json(e.path().parent_path() / (e.path().stem().string() + ".expect.json"));
    const auto r = d.post("/v1/jobs", read_json(e.path()).dump());
    INFO(name << ": " << r.status << " " << r.body);
    REQUIRE(r.status == 422);
    CHECK(r.json().at("error").at("path") == expect.at("path"));
    ++invalid;
  }
  CHECK(valid >= 6 + 30);  // the examples and the paper's scenes
  CHECK(invalid >= 8);
  CHECK(d.get("/v1/jobs").json().at("total") == 0);  // dry runs and refusals queue nothing
}
