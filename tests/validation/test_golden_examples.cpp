// Every example job (schema/examples and the paper's scenes) at quick settings (a few steps, one
// thread, FFTW's estimate planner) against the final values recorded in
// tests/validation/golden/final_values.json: a redesign of the engine must leave them as they
// were. On the machine that recorded them they are equal bit for bit; another CPU may round
// differently in FFTW's vector code, hence the 1e-12 bound; how many matched exactly is printed.
// GHOSTFLOW_WRITE_GOLDEN=1 writes the file anew (after a change of the physics, said why in its
// commit).
#include "sim/run/simulation.hpp"
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "wire/result_json.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using json = nlohmann::json;
namespace fs = std::filesystem;
namespace sim = ghostflow::sim;

namespace {

const fs::path examples = fs::path(GHOSTFLOW_SOURCE_DIR) / "schema" / "examples";
const fs::path golden_file = fs::path(GHOSTFLOW_SOURCE_DIR) / "tests" / "validation" / "golden" / "final_values.json";
constexpr int quick_steps = 6;

// The job cut to a few steps with one sample at the end; its physics as given.
json quick(json job) {
  job.erase("sweep");
  auto& time = job["time"];
  const double dt = time.contains("dt") && time["dt"].is_number() ? time["dt"].get<double>() : 1e-3;
  time["end"] = quick_steps * dt;
  auto& outputs = job["outputs"];
  outputs["every"] = quick_steps * dt;
  for (const char* heavy : {"snapshots", "profiles", "histograms"}) outputs.erase(heavy);
  job["numerics"]["threads"] = 1;
  job["numerics"]["fft_planning"] = "estimate";
  return job;
}

// Its final values, and every capsule's.
json final_values(const json& job) {
  const sim::Scene scene = ghostflow::spec::parse_job(job);
  sim::MemorySink sink;
  const sim::RunSummary summary = sim::run_simulation_reporting_errors(scene, sink);
  const json result = ghostflow::wire::result_json("golden", ghostflow::spec::normalised_spec(scene, job), summary, sink, {});
  json out = {{"status", result.at("status")}, {"final", result.value("final", json::object())}};
  if (result.contains("capsules"))
    for (const auto& c : result["capsules"]) out["capsules"].push_back(c.value("final", json::object()));
  return out;
}

std::vector<fs::path> example_files() {
  std::vector<fs::path> files;
  for (const fs::path& folder : {examples, examples / "paper"})
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string key_of(const fs::path& file) { return fs::relative(file, examples).string(); }

// Walks two documents of the same shape, counting numbers equal exactly, and the largest relative
// difference of the others.
void compare(const json& want, const json& got, const std::string& where, int& exact, double& worst,
             std::string& worst_at) {
  if (want.is_number() && got.is_number()) {
    const double a = want.get<double>(), b = got.get<double>();
    if (a == b) {
      ++exact;
      return;
    }
    const double rel = std::fabs(a - b) / std::max(std::fabs(a), 1e-300);
    if (rel > worst) {
      worst = rel;
      worst_at = where;
    }
    return;
  }
  if (want.is_object()) {
    for (const auto& [k, v] : want.items()) {
      INFO(where << "/" << k);
      REQUIRE(got.contains(k));
      compare(v, got.at(k), where + "/" + k, exact, worst, worst_at);
    }
    CHECK(got.size() == want.size());
    return;
  }
  if (want.is_array()) {
    REQUIRE(got.is_array());
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i) compare(want[i], got[i], where + "/" + std::to_string(i), exact, worst, worst_at);
    return;
  }
  CHECK(want == got);
}

}  // namespace

TEST_CASE("every example's final values at quick settings are what they were recorded as", "[golden]") {
  json got = json::object();
  for (const auto& file : example_files()) {
    std::ifstream in(file);
    got[key_of(file)] = final_values(quick(json::parse(in)));
  }
  if (std::getenv("GHOSTFLOW_WRITE_GOLDEN")) {
    fs::create_directories(golden_file.parent_path());
    std::ofstream out(golden_file);
    // nlohmann writes the shortest text that reads back as the same double.
    out << got.dump(1) << '\n';
    WARN("wrote " << golden_file);
    return;
  }
  std::ifstream in(golden_file);
  REQUIRE(in);
  const json want = json::parse(in);
  CHECK(got.size() == want.size());
  int exact = 0;
  double worst = 0;
  std::string worst_at;
  for (const auto& [name, values] : want.items()) {
    INFO(name);
    REQUIRE(got.contains(name));
    compare(values, got[name], name, exact, worst, worst_at);
  }
  WARN(exact << " final values equal bit for bit; the largest relative difference of the others "
             << worst << (worst_at.empty() ? "" : " at " + worst_at));
  CHECK(worst <= 1e-12);
}
