// client-cli/cli_app: the command line parses into the options the commands read, and mistakes
// are refused with the usage exit status before anything is sent.
#include "cli_app.hpp"
#include "exit_codes.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <sstream>
#include <vector>

using ghostflow::cli::CliOptions;
using ghostflow::cli::parse_command_line;
using ghostflow::cli::parsed_ok;
namespace exit_code = ghostflow::cli::exit_code;

namespace {

struct Parsed {
  int code;
  CliOptions options;
  std::string out, err;
};

Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "ghostflow");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  Parsed p;
  std::ostringstream out, err;
  p.code = parse_command_line(static_cast<int>(argv.size()), argv.data(), p.options, out, err);
  p.out = out.str();
  p.err = err.str();
  return p;
}

// Sets GHOSTFLOW_URL for one scope (the tests run one at a time in one process).
struct ScopedEnv {
  explicit ScopedEnv(const char* value) {
    if (const char* old = std::getenv("GHOSTFLOW_URL")) saved = old;
    if (value) ::setenv("GHOSTFLOW_URL", value, 1);
    else ::unsetenv("GHOSTFLOW_URL");
  }
  ~ScopedEnv() {
    if (saved) ::setenv("GHOSTFLOW_URL", saved->c_str(), 1);
    else ::unsetenv("GHOSTFLOW_URL");
  }
  std::optional<std::string> saved;
};

}  // namespace

TEST_CASE("the server URL comes from --server, else GHOSTFLOW_URL, else the default", "[cli][args]") {
  {
    ScopedEnv env(nullptr);
    CHECK(parse({"list"}).options.server == "http://127.0.0.1:8787");
  }
  {
    ScopedEnv env("http://10.0.0.5:9000");
    CHECK(parse({"list"}).options.server == "http://10.0.0.5:9000");
    CHECK(parse({"--server", "http://other:1", "list"}).options.server == "http://other:1");
    // Global options may also follow the subcommand.
    CHECK(parse({"list", "--server", "http://after:2"}).options.server == "http://after:2");
  }
  {
    ScopedEnv env("");  // set but empty: as if unset
    CHECK(parse({"list"}).options.server == "http://127.0.0.1:8787");
  }
}

TEST_CASE("submit takes a file or - and the wait options", "[cli][args]") {
  const auto p = parse({"submit", "job.json", "--wait", "--poll", "0.2", "--max-wait", "60", "-q"});
  REQUIRE(p.code == parsed_ok);
  CHECK(p.options.command == "submit");
  CHECK(p.options.job_file == "job.json");
  CHECK(p.options.submit_wait);
  CHECK(p.options.wait.poll_s == 0.2);
  CHECK(p.options.wait.max_wait_s == 60);
  CHECK(p.options.wait.quiet);
  CHECK(parse({"submit", "-"}).options.job_file == "-");
  CHECK(parse({"submit", "-", "--dry-run"}).options.dry_run);
  CHECK(parse({"submit"}).code == exit_code::usage);
  CHECK(parse({"submit", "x.json", "--poll", "0"}).code == exit_code::usage);
}

TEST_CASE("list, status, wait and cancel take their arguments", "[cli][args]") {
  const auto l = parse({"list", "--status", "running", "-n", "5", "--offset", "10"});
  REQUIRE(l.code == parsed_ok);
  CHECK(l.options.list.status == std::optional<std::string>("running"));
  CHECK(l.options.list.limit == 5);
  CHECK(l.options.list.offset == 10);
  CHECK(parse({"list", "--status", "done"}).code == exit_code::usage);
  CHECK(parse({"list", "-n", "0"}).code == exit_code::usage);

  CHECK(parse({"status", "42"}).options.id == "42");
  CHECK(parse({"status", "42", "--json"}).options.as_json);
  CHECK(parse({"status"}).code == exit_code::usage);
  CHECK(parse({"wait", "42"}).options.command == "wait");
  CHECK(parse({"cancel", "42"}).options.command == "cancel");
}

TEST_CASE("fetch knows which parts come in which formats", "[cli][args]") {
  const auto f = parse({"fetch", "7", "--what", "series", "--format", "csv", "--fields", "taylor_D,area_ratio", "-o", "s.csv"});
  REQUIRE(f.code == parsed_ok);
  CHECK(f.options.what == "series");
  CHECK(f.options.format == "csv");
  CHECK(f.options.fields == std::vector<std::string>{"taylor_D", "area_ratio"});
  CHECK(f.options.output == "s.csv");

  const auto d = parse({"fetch", "7"});
  CHECK(d.options.what == "result");
  CHECK(d.options.format == "json");
  CHECK(d.options.output == "");  // stdout

  const auto csv_result = parse({"fetch", "7", "--format", "csv"});
  CHECK(csv_result.code == exit_code::usage);
  CHECK_THAT(csv_result.err, Catch::Contains("a result is JSON"));
  CHECK(parse({"fetch", "7", "--what", "histograms", "--fields", "x"}).code == exit_code::usage);
  CHECK(parse({"fetch", "7", "--what", "everything"}).code == exit_code::usage);
}

TEST_CASE("plot needs an output file and either a job id or --input", "[cli][args]") {
  CHECK(parse({"plot", "7", "-o", "p.svg"}).code == parsed_ok);
  CHECK(parse({"plot", "7"}).code == exit_code::usage);
  CHECK(parse({"plot", "-o", "p.svg"}).code == exit_code::usage);
  const std::string here = GHOSTFLOW_SOURCE_DIR "/schema/examples/quick.json";  // any existing file
  CHECK(parse({"plot", "--input", here, "-o", "p.svg"}).options.input == here);
  CHECK(parse({"plot", "7", "--input", here, "-o", "p.svg"}).code == exit_code::usage);
  CHECK(parse({"plot", "--input", "/no/such/file.json", "-o", "p.svg"}).code == exit_code::usage);
}

TEST_CASE("help exits 0 and names the exit statuses, no subcommand is a usage error", "[cli][args]") {
  const auto h = parse({"--help"});
  CHECK(h.code == exit_code::ok);
  CHECK_THAT(h.out, Catch::Contains("Exit status"));
  CHECK(parse({}).code == exit_code::usage);
  CHECK(parse({"frobnicate"}).code == exit_code::usage);
  CHECK(parse({"--timeout", "-1", "list"}).code == exit_code::usage);
}

TEST_CASE("sweeps pages like list, sweep takes an id and --cancel", "[cli][args]") {
  const auto s = parse({"sweeps", "-n", "5", "--offset", "10", "--json"});
  REQUIRE(s.code == parsed_ok);
  CHECK(s.options.command == "sweeps");
  CHECK(s.options.list.limit == 5);
  CHECK(s.options.list.offset == 10);
  CHECK(s.options.as_json);
  CHECK(parse({"sweeps", "-n", "0"}).code == exit_code::usage);
  CHECK(parse({"sweeps", "--status", "running"}).code == exit_code::usage);  // sweeps have no status filter

  const auto one = parse({"sweep", "3", "--cancel"});
  REQUIRE(one.code == parsed_ok);
  CHECK(one.options.command == "sweep");
  CHECK(one.options.id == "3");
  CHECK(one.options.cancel_sweep);
  CHECK_FALSE(parse({"sweep", "3"}).options.cancel_sweep);
  CHECK(parse({"sweep"}).code == exit_code::usage);
}

TEST_CASE("report needs a sweep id, a positive tolerance, and one output format", "[cli][args]") {
  const auto d = parse({"report", "3"});
  REQUIRE(d.code == parsed_ok);
  CHECK(d.options.command == "report");
  CHECK(d.options.id == "3");
  CHECK(d.options.report.quantity == "taylor_D");
  CHECK(d.options.report.tolerance == 0.01);
  CHECK(d.options.output == "");
  CHECK_FALSE(d.options.markdown);

  const auto r = parse({"report", "3", "--quantity", "area_change", "--tolerance", "0.002", "-o", "errors.svg", "--markdown"});
  REQUIRE(r.code == parsed_ok);
  CHECK(r.options.report.quantity == "area_change");
  CHECK(r.options.report.tolerance == 0.002);
  CHECK(r.options.output == "errors.svg");
  CHECK(r.options.markdown);

  const auto no_id = parse({"report"});
  CHECK(no_id.code == exit_code::usage);
  CHECK_THAT(no_id.err, Catch::Contains("id"));
  CHECK(parse({"report", "3", "--tolerance", "0"}).code == exit_code::usage);
  CHECK(parse({"report", "3", "--tolerance", "-0.01"}).code == exit_code::usage);
  CHECK(parse({"report", "3", "--tolerance", "tight"}).code == exit_code::usage);
  CHECK(parse({"report", "3", "--json", "--markdown"}).code == exit_code::usage);
  CHECK(parse({"report", "3", "--json", "-o", "e.svg"}).code == parsed_ok);
}

TEST_CASE("help lists the sweep commands and shows a report example", "[cli][args]") {
  const auto h = parse({"--help"});
  CHECK_THAT(h.out, Catch::Contains("sweeps"));
  CHECK_THAT(h.out, Catch::Contains("report"));
  CHECK_THAT(h.out, Catch::Contains("ghostflow report SWEEP_ID --tolerance 0.01 -o errors.svg"));
  const auto r = parse({"report", "--help"});
  CHECK(r.code == exit_code::ok);
  CHECK_THAT(r.out, Catch::Contains("--tolerance"));
  CHECK_THAT(r.out, Catch::Contains("--markdown"));
  CHECK_THAT(r.out, Catch::Contains("--regimes"));
  CHECK_THAT(r.out, Catch::Contains("--svg"));
  CHECK_THAT(h.out, Catch::Contains("ghostflow report SWEEP_ID --regimes --svg regimes.svg"));
}

TEST_CASE("report --regimes takes --svg, and refuses the quantity report's outputs", "[cli][args]") {
  const auto r = parse({"report", "3", "--regimes", "--svg", "map.svg"});
  REQUIRE(r.code == parsed_ok);
  CHECK(r.options.regimes);
  CHECK(r.options.svg == "map.svg");
  CHECK(r.options.id == "3");
  CHECK_FALSE(parse({"report", "3"}).options.regimes);
  CHECK(parse({"report", "3", "--regimes"}).code == parsed_ok);
  const auto svg_alone = parse({"report", "3", "--svg", "map.svg"});
  CHECK(svg_alone.code == exit_code::usage);
  CHECK_THAT(svg_alone.err, Catch::Contains("--regimes"));
  CHECK(parse({"report", "3", "--regimes", "--json"}).code == exit_code::usage);
  CHECK(parse({"report", "3", "--regimes", "--markdown"}).code == exit_code::usage);
  CHECK(parse({"report", "3", "--regimes", "-o", "e.svg"}).code == exit_code::usage);
}
