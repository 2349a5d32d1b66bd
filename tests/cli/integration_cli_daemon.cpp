// The real `ghostflow` binary against a real `ghostflowd serve` on loopback (one daemon per test
// case, in its own data directory, stopped at the end): what a user does, end to end.
#include "integration_support.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

using ghostflow::test::CliRun;
using ghostflow::test::Daemon;
using ghostflow::test::schema_violation;
using json = nlohmann::json;
using namespace std::chrono_literals;

namespace {

const std::string quick_job = GHOSTFLOW_SOURCE_DIR "/schema/examples/quick.json";

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

// Prints what a failing run said: its output is the evidence.
void show(const CliRun& r) {
  UNSCOPED_INFO("exit " << r.exit_code << "\nstdout:\n" << r.out << "\nstderr:\n" << r.err);
}

std::string read(const std::filesystem::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("submit --wait runs quick.json to success, fetch, csv and plot take its data home", "[cli][integration]") {
  Daemon daemon;
  INFO("daemon " << daemon.url());

  const CliRun submit = daemon.cli({"submit", quick_job, "--wait", "--poll", "0.1"}, 120s);
  show(submit);
  REQUIRE(submit.exit_code == 0);
  const std::string id = trim(submit.out.substr(0, submit.out.find('\n')));
  CHECK_FALSE(id.empty());
  CHECK_THAT(submit.out, Catch::Contains("succeeded: D = "));
  CHECK_THAT(submit.out, Catch::Contains("vs linear theory: final"));
  CHECK_THAT(submit.out, Catch::Contains("wall time"));
  CHECK_THAT(submit.err, Catch::Contains("gd*t"));  // the progress display (plain lines: not a TTY)

  const auto result_file = daemon.data_dir() / "result.json";
  const CliRun fetch = daemon.cli({"fetch", id, "-o", result_file.string()});
  show(fetch);
  REQUIRE(fetch.exit_code == 0);
  const json result = json::parse(read(result_file));
  CHECK(result["status"] == "succeeded");
  CHECK(result["series"]["t"].size() == 21);
  CHECK(schema_violation("result.schema.json", result_file) == "");

  const CliRun csv = daemon.cli({"fetch", id, "--what", "series", "--format", "csv", "--fields", "taylor_D"});
  show(csv);
  REQUIRE(csv.exit_code == 0);
  CHECK_THAT(csv.out, Catch::Contains("taylor_D"));
  CHECK(std::count(csv.out.begin(), csv.out.end(), '\n') == 22);  // header + 21 samples

  const CliRun series = daemon.cli({"fetch", id, "--what", "series", "--format", "json"});
  show(series);
  REQUIRE(series.exit_code == 0);
  CHECK(json::parse(series.out).is_object());

  const auto svg = daemon.data_dir() / "quick.svg";
  const CliRun plot = daemon.cli({"plot", id, "-o", svg.string()});
  show(plot);
  REQUIRE(plot.exit_code == 0);
  const std::string drawing = read(svg);
  CHECK_THAT(drawing, Catch::StartsWith("<?xml"));
  CHECK_THAT(drawing, Catch::Contains("linear theory"));

  const CliRun list = daemon.cli({"list"});
  show(list);
  CHECK(list.exit_code == 0);
  CHECK_THAT(list.out, Catch::Contains("quick"));
  CHECK_THAT(list.out, Catch::Contains("succeeded"));
}

TEST_CASE("cancel stops a long job, and wait then exits 1", "[cli][integration]") {
  Daemon daemon;
  INFO("daemon " << daemon.url());
  // quick.json run for 1000 shear times at a twentieth of its dt: hours of work, so it is surely
  // running when cancelled. (At its own dt the soft membrane ends on its own, runaway volume at
  // gd t = 80, after about 13 s, which a loaded machine's status polling could outlast.)
  json job = json::parse(read(quick_job));
  job["name"] = "long";
  job["time"]["dt"] = 1e-4;
  job["time"]["end"] = 1000;
  const CliRun submit = daemon.cli({"submit", "-"}, 30s, job.dump());
  show(submit);
  REQUIRE(submit.exit_code == 0);
  const std::string id = trim(submit.out);

  // Until it runs (bounded): a queued job is cancelled too, but the point is stopping a run.
  for (int i = 0; i < 100; ++i) {
    const CliRun s = daemon.cli({"status", id, "--json"});
    if (s.exit_code == 0 && json::parse(s.out).value("status", "") == "running") break;
    std::this_thread::sleep_for(100ms);
  }
  const CliRun cancel = daemon.cli({"cancel", id});
  show(cancel);
  CHECK(cancel.exit_code == 0);

  const CliRun wait = daemon.cli({"wait", id, "--max-wait", "30", "--poll", "0.1"}, 60s);
  show(wait);
  CHECK(wait.exit_code == 1);
  CHECK_THAT(wait.out, Catch::StartsWith("cancelled"));

  const CliRun again = daemon.cli({"cancel", id});  // a finished job cannot be cancelled
  show(again);
  CHECK(again.exit_code == 2);
  CHECK_THAT(again.err, Catch::Contains("HTTP 409"));
}

TEST_CASE("an invalid job is refused with its JSON path and a non-zero exit", "[cli][integration]") {
  Daemon daemon;
  const CliRun odd = daemon.cli({"submit", GHOSTFLOW_SOURCE_DIR "/schema/examples/invalid/odd_grid.json"});
  show(odd);
  CHECK(odd.exit_code == 2);
  CHECK(odd.out == "");  // no id: nothing was queued
  CHECK_THAT(odd.err, Catch::Contains("/domain/grid: must be even"));
  CHECK_THAT(odd.err, Catch::Contains("[odd_grid]"));

  const CliRun malformed = daemon.cli({"submit", "-"}, 30s, "{\"capsule\": ");
  show(malformed);
  CHECK(malformed.exit_code == 2);
  CHECK_THAT(malformed.err, Catch::Contains("HTTP 400"));

  const CliRun unknown = daemon.cli({"status", "999999"});
  show(unknown);
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("HTTP 404"));
}

TEST_CASE("without a daemon the client names the URL and suggests ghostflowd serve", "[cli][integration]") {
  ghostflow::test::TempDir scratch;
  std::string url;
  {
    Daemon daemon;  // a port that was just ours and is free again once it stops
    url = daemon.url();
  }
  const CliRun r = ghostflow::test::run_cli(url, {"list"}, 30s, scratch.path());
  show(r);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Catch::Contains("cannot reach the daemon at " + url));
  CHECK_THAT(r.err, Catch::Contains("ghostflowd serve"));
}

TEST_CASE("a refinement sweep is submitted, followed and reported as a table and an error plot",
          "[cli][integration]") {
  Daemon daemon;
  const std::string sweep_job = GHOSTFLOW_SOURCE_DIR "/schema/examples/sweep_grid_refinement.json";
  const CliRun submit = daemon.cli({"submit", sweep_job, "--wait", "--poll", "0.1", "-q"}, 120s);
  show(submit);
  REQUIRE(submit.exit_code == 0);
  const std::string sweep_id = trim(submit.out.substr(0, submit.out.find('\n')));
  CHECK_THAT(submit.out, Catch::Contains("3 succeeded"));

  const CliRun md = daemon.cli({"report", sweep_id, "--markdown", "--tolerance", "0.5"});
  show(md);
  REQUIRE(md.exit_code == 0);
  CHECK_THAT(md.out, Catch::Contains("| ID | domain.grid | STATUS |"));
  CHECK_THAT(md.out, Catch::Contains("richardson"));
  // A tolerance every run meets: the cheapest is the child with the least wall time, whichever
  // grid that was on this (loaded) machine. Wall times are measured, so the test reads them from
  // the daemon's own table instead of assuming the coarsest grid ran fastest.
  const CliRun table = daemon.cli({"report", sweep_id, "--json"});
  REQUIRE(table.exit_code == 0);
  std::string fastest;
  double least = 1e300;
  const auto rows = nlohmann::json::parse(table.out).at("rows");
  for (const auto& row : rows)
    if (row.value("wall_s", 1e300) < least) {
      least = row.at("wall_s").get<double>();
      fastest = row.at("id").get<std::string>();
    }
  REQUIRE_FALSE(fastest.empty());
  CHECK_THAT(md.out, Catch::Contains("cheapest run within 0.5: job " + fastest + " ("));

  const auto svg_file = daemon.data_dir() / "errors.svg";
  const CliRun plot = daemon.cli({"report", sweep_id, "-o", svg_file.string()});
  show(plot);
  REQUIRE(plot.exit_code == 0);
  const std::string svg = read(svg_file);
  std::size_t markers = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++markers;
  CHECK(markers == 3);

  const CliRun unknown = daemon.cli({"report", "999"});
  CHECK(unknown.exit_code != 0);
  CHECK_THAT(unknown.err, Catch::Contains("unknown_sweep"));
}

TEST_CASE("report --regimes prints a row per child of a sweep over the membrane modulus, and its map",
          "[cli][integration]") {
  Daemon daemon;
  // Two tiny children: too short to classify, but each has a result and a motion block.
  json job = json::parse(read(quick_job));
  job["name"] = "regimes";
  job["domain"]["grid"] = 16;
  job["capsule"]["mesh"]["n"] = 8;
  job["time"]["end"] = 0.2;
  job["sweep"] = {{"capsule.membrane.G", {0.05, 0.1}}};
  const CliRun submit = daemon.cli({"submit", "-", "--wait", "--poll", "0.1", "-q"}, 120s, job.dump());
  show(submit);
  REQUIRE(submit.exit_code == 0);
  std::istringstream lines(submit.out);
  std::string sweep_id;
  std::getline(lines, sweep_id);
  sweep_id = trim(sweep_id);
  REQUIRE_FALSE(sweep_id.empty());

  const CliRun sweep = daemon.cli({"sweep", sweep_id, "--json"});
  REQUIRE(sweep.exit_code == 0);
  std::vector<std::string> ids;
  const json children = json::parse(sweep.out).at("jobs");
  for (const auto& child : children) ids.push_back(child.at("id").get<std::string>());
  REQUIRE(ids.size() == 2);

  const auto svg_file = daemon.data_dir() / "regimes.svg";
  const CliRun report = daemon.cli({"report", sweep_id, "--regimes", "--svg", svg_file.string()});
  show(report);
  REQUIRE(report.exit_code == 0);
  CHECK_THAT(report.out, Catch::Contains("motion regimes"));
  CHECK_THAT(report.out, Catch::Contains("REGIME"));
  // A row per child: its id first, its status last.
  int rows = 0;
  std::istringstream out(report.out);
  for (std::string line; std::getline(out, line);) {
    std::istringstream words(line);
    std::string first, last;
    words >> first;
    for (std::string w; words >> w;) last = w;
    if (std::find(ids.begin(), ids.end(), first) != ids.end()) {
      ++rows;
      CHECK(last == "succeeded");
      CHECK_THAT(line, !Catch::Contains("no motion"));
    }
  }
  CHECK(rows == 2);
  const std::string svg = read(svg_file);
  CHECK_THAT(svg, Catch::Contains("class=\"regime "));
  CHECK_THAT(svg, Catch::Contains("class=\"legend\""));
}

TEST_CASE("the CLI reaches the daemon over its Unix socket with --server unix:PATH, no token needed",
          "[cli][integration]") {
  ghostflow::test::TempDir run;
  const std::string socket = (run.path() / "gf.sock").string();
  Daemon d(30s, {"--listen", "unix:" + socket});
  const CliRun submitted = ghostflow::test::run_cli("unix:" + socket, {"submit", "--wait", quick_job}, 120s, run.path());
  show(submitted);
  REQUIRE(submitted.exit_code == 0);
  const CliRun listed = ghostflow::test::run_cli("unix:" + socket, {"list"}, 60s, run.path());
  show(listed);
  REQUIRE(listed.exit_code == 0);
  CHECK(listed.out.find("quick") != std::string::npos);
  // Once a token exists, TCP needs one; the socket still does not: the kernel names its users.
  d.create_token("alice");
  const CliRun over_tcp = d.cli({"list"});
  CHECK(over_tcp.exit_code != 0);
  const CliRun over_socket = ghostflow::test::run_cli("unix:" + socket, {"list"}, 60s, run.path());
  show(over_socket);
  CHECK(over_socket.exit_code == 0);
  // whoami names the uid's user; over the socket the daemon's own account is an admin.
  const CliRun who = ghostflow::test::run_cli("unix:" + socket, {"whoami"}, 60s, run.path());
  show(who);
  CHECK(who.exit_code == 0);
  CHECK(who.out.find("(admin") != std::string::npos);
}
