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

TEST_CASE("help exits 0 and names the exit statuses; no subcommand is a usage error", "[cli][args]") {
  const auto h = parse({"--help"});
  CHECK(h.code == exit_code::ok);
  CHECK_THAT(h.out, Catch::Contains("Exit status"));
  CHECK(parse({}).code == exit_code::usage);
  CHECK(parse({"frobnicate"}).code == exit_code::usage);
  CHECK(parse({"--timeout", "-1", "list"}).code == exit_code::usage);
}
