// One table of error codes (common/wire/error_codes.*): docs/api.md lists exactly its rows, and
// every code the spec layer gives the agreement cases and the invalid examples is declared there.
#include "spec/job_spec.hpp"
#include "spec/sweep.hpp"
#include "wire/error_codes.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace ghostflow;
using json = nlohmann::json;

namespace {

std::string source_text(const std::string& relative) {
  std::ifstream in(std::string(GHOSTFLOW_SOURCE_DIR) + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// RFC 7386 merge patch, as tests/schema/agreement_cases.json uses it.
void merge_patch(json& target, const json& patch) {
  if (!patch.is_object()) {
    target = patch;
    return;
  }
  if (!target.is_object()) target = json::object();
  for (const auto& [k, v] : patch.items()) {
    if (v.is_null()) target.erase(k);
    else merge_patch(target[k], v);
  }
}

}  // namespace

TEST_CASE("the error table of docs/api.md equals `ghostflowd errors`", "[wire][docs]") {
  std::string table;
  FILE* p = popen((std::string(GHOSTFLOWD_PATH) + " errors").c_str(), "r");
  REQUIRE(p);
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) table.append(buf, n);
  REQUIRE(pclose(p) == 0);
  REQUIRE(table.find("| `malformed_json` |") != std::string::npos);
  INFO("regenerate with: ./build/server/ghostflowd errors, into docs/api.md");
  CHECK(source_text("docs/api.md").find(table) != std::string::npos);
}

TEST_CASE("the error table of docs/api.md lists every declared code with its status, and nothing else", "[wire][docs]") {
  const std::string readme = source_text("docs/api.md");
  std::set<std::string> listed;
  std::istringstream lines(readme);
  std::string line;
  while (std::getline(lines, line)) {
    // Rows look like "| 400 | `malformed_json` | request | ... |".
    const auto tick = line.find("| `");
    if (line.rfind("| ", 0) != 0 || tick == std::string::npos) continue;
    const auto end = line.find('`', tick + 3);
    const std::string code = line.substr(tick + 3, end - tick - 3);
    const std::string status = line.substr(2, line.find(' ', 2) - 2);
    const wire::ErrorCode* e = wire::find_error_code(code);
    if (!e) continue;  // another table's row (the field table has paths in backticks)
    INFO(line);
    listed.insert(code);
    CHECK(status == (e->http_status ? std::to_string(e->http_status) : std::string("job")));
  }
  for (const auto& e : wire::error_codes()) {
    INFO(e.code);
    CHECK(listed.count(std::string(e.code)) == 1);
  }
}

TEST_CASE("every code the spec layer reports is a declared spec code", "[wire]") {
  const json quick = json::parse(source_text("schema/examples/quick.json"));
  const json cases = json::parse(source_text("tests/schema/agreement_cases.json")).at("cases");
  std::vector<json> jobs;
  for (const auto& c : cases) {
    json job = quick;
    merge_patch(job, c.at("patch"));
    jobs.push_back(job);
  }
  for (const auto& entry : std::filesystem::directory_iterator(std::string(GHOSTFLOW_SOURCE_DIR) + "/schema/examples/invalid"))
    if (entry.path().extension() == ".json" && entry.path().string().find(".expect.") == std::string::npos)
      jobs.push_back(json::parse(std::ifstream(entry.path())));
  std::set<std::string> seen;
  for (const auto& job : jobs) {
    try {
      if (job.contains("sweep")) spec::expand_sweep(job);
      else spec::parse_job(job);
    } catch (const spec::SpecException& e) {
      for (const auto& err : e.errors()) seen.insert(err.code);
    }
  }
  CHECK(seen.size() >= 10);
  for (const auto& code : seen) {
    INFO(code);
    const wire::ErrorCode* e = wire::find_error_code(code);
    REQUIRE(e);
    CHECK(e->source == wire::ErrorSource::spec);
    CHECK(e->http_status == 422);
  }
}

TEST_CASE("a refusal's status comes from the table, an undeclared code is a bug", "[wire]") {
  CHECK(wire::http_status_of("queue_full") == 503);
  CHECK(wire::http_status_of("unknown_field") == 422);
  CHECK_THROWS_AS(wire::http_status_of("no_such_code"), std::logic_error);
  CHECK_THROWS_AS(wire::http_status_of("cancelled"), std::logic_error);  // a job outcome, not a refusal
}

TEST_CASE("result.schema.json lists exactly the declared warning codes", "[wire][docs]") {
  const json schema = json::parse(source_text("schema/result.schema.json"));
  const json listed = schema.at("/properties/warnings/items/properties/code/enum"_json_pointer);
  std::set<std::string> declared;
  for (const auto& e : wire::error_codes())
    if (e.source == wire::ErrorSource::warning) declared.insert(std::string(e.code));
  CHECK(std::set<std::string>(listed.begin(), listed.end()) == declared);
}
