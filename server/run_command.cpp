#include "run_command.hpp"

#include "run_sink.hpp"
#include "sim/run/simulation.hpp"
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "spec/json_input.hpp"
#include "wire/result_json.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <ctime>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

constexpr int exit_succeeded = 0;
constexpr int exit_failed = 1;
constexpr int exit_invalid = 2;

// Everything on stdout is JSON, so scripts can read it whatever happened.
void print(const json& j) { std::cout << j.dump(2, ' ', false, json::error_handler_t::replace) << std::endl; }

int refuse(const std::string& code, const std::string& message) {
  print({{"error", {{"code", code}, {"message", message}}}});
  return exit_invalid;
}

std::optional<std::string> read_text(const std::string& file) {
  std::ostringstream text;
  if (file == "-") {
    text << std::cin.rdbuf();
    return text.str();
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  text << in.rdbuf();
  return text.str();
}

// A local run has no daemon to hand out ids: name and start time tell runs apart.
std::string local_id(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", std::gmtime(&now));
  return file_stem_of(name) + "-" + stamp;
}

}  // namespace

int run_command(const RunOptions& options) {
  const auto text = read_text(options.job_file);
  if (!text) return refuse("unreadable_job", "cannot read job file '" + options.job_file + "'");

  auto parsed = spec::parse_json_input(*text, "the job file");
  if (const auto* error = std::get_if<spec::JsonInputError>(&parsed)) return refuse(error->code, error->message);
  const json job = std::move(std::get<json>(parsed));

  sim::Scene scene;
  try {
    scene = spec::parse_job(job);
  } catch (const spec::SpecException& e) {
    print(wire::spec_error_json(e));
    return exit_invalid;
  }
  if (options.threads > 0) scene.numerics.threads = options.threads;
  const json spec = spec::normalised_spec(scene, job);

  if (!scene.outputs.snapshot_times.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.output_dir, ec);
    if (ec) return refuse("unwritable_output_dir", "cannot create '" + options.output_dir + "': " + ec.message());
  }

  RunSink sink(options.output_dir, file_stem_of(scene.name));
  install_stop_signals();
  spdlog::info("running '{}': {}{} steps of dt = {}, grid {}^3, {} thread(s)", scene.name,
               scene.time.dt_auto ? "about " : "", std::lround(scene.time.end / scene.time.dt), scene.time.dt,
               scene.domain.grid, scene.numerics.threads);
  if (scene.time.dt_auto) spdlog::info("dt auto: the run estimates the explicit limit before it starts");

  // Always a result, so that stdout stays one JSON document.
  const sim::RunSummary summary = sim::run_simulation_reporting_errors(scene, sink);

  spdlog::info("{} after {} steps in {:.2f} s", wire::to_string(summary.status), summary.steps, summary.wall_s);
  print(wire::result_json(local_id(scene.name), spec, summary, sink, sink.snapshot_files()));
  return summary.status == sim::RunSummary::Status::succeeded ? exit_succeeded : exit_failed;
}

}  // namespace ghostflow::server
