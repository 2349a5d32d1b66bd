#include "integration_support.hpp"

#define BOOST_PROCESS_USE_STD_FS  // Boost.Filesystem is not installed; std::filesystem is enough
#include <boost/process.hpp>

#include <csignal>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ghostflow::test {

namespace bp = boost::process;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Waits for `child` until `deadline`; kills it after. Returns its exit code, or -1 if killed.
int wait_bounded(bp::child& child, std::chrono::milliseconds deadline) {
  if (child.wait_for(deadline)) return child.exit_code();
  child.terminate();
  return -1;
}

int counter = 0;  // distinguishes the scratch files of successive runs

}  // namespace

TempDir::TempDir() {
  std::random_device rd;
  path_ = fs::temp_directory_path() / ("ghostflow-cli-test-" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

struct Daemon::Process {
  bp::child child;
};

Daemon::Daemon(std::chrono::seconds startup, const std::vector<std::string>& extra) {
  const fs::path addr_file = dir_.path() / "listen.addr";
  std::vector<std::string> args = {"serve", "--listen", "127.0.0.1:0", "--data", dir_.path().string(), "--workers", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  process_ = std::make_unique<Process>(Process{bp::child(
      GHOSTFLOWD_PATH, bp::args(args),
      bp::std_out > (dir_.path() / "daemon.out").string(), bp::std_err > (dir_.path() / "daemon.log").string(),
      bp::std_in < bp::null)});
  const auto until = std::chrono::steady_clock::now() + startup;
  while (std::chrono::steady_clock::now() < until) {
    if (!process_->child.running()) throw std::runtime_error("ghostflowd serve exited at start:\n" + log());
    // The daemon writes the file once it listens; a partial write has no newline or port yet.
    std::string addr = slurp(addr_file);
    addr = addr.substr(0, addr.find('\n'));
    if (addr.find(':') != std::string::npos && addr.back() != ':') {
      std::string trimmed = addr;
      while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) trimmed.pop_back();
      url_ = "http://" + trimmed;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  throw std::runtime_error("ghostflowd serve wrote no listen.addr within " + std::to_string(startup.count()) + " s:\n" + log());
}

Daemon::~Daemon() {
  if (!process_ || !process_->child.running()) return;
  ::kill(process_->child.id(), SIGTERM);  // a clean stop, as an operator would
  if (!process_->child.wait_for(std::chrono::seconds(10))) process_->child.terminate();
}

std::string Daemon::log() const { return slurp(dir_.path() / "daemon.log"); }

CliRun Daemon::cli(const std::vector<std::string>& args, std::chrono::seconds deadline,
                   const std::string& stdin_text) const {
  return run_cli(url_, args, deadline, dir_.path(), stdin_text);
}

CliRun Daemon::cli_with_token(const std::string& token, const std::vector<std::string>& args) const {
  return run_cli(url_, args, std::chrono::seconds(60), dir_.path(), "", token);
}

std::string Daemon::create_token(const std::string& user) const {
  const fs::path out = dir_.path() / ("token-" + user + ".out");
  bp::child child(GHOSTFLOWD_PATH, bp::args({"token", "create", "--data", dir_.path().string(), "--user", user}),
                  bp::std_out > out.string(), bp::std_err > bp::null, bp::std_in < bp::null);
  if (wait_bounded(child, std::chrono::seconds(30)) != 0) throw std::runtime_error("ghostflowd token create failed");
  std::string token = slurp(out);
  while (!token.empty() && std::isspace(static_cast<unsigned char>(token.back()))) token.pop_back();
  return token;
}

CliRun run_cli(const std::string& url, const std::vector<std::string>& args, std::chrono::seconds deadline,
               const fs::path& scratch, const std::string& stdin_text, const std::string& token) {
  const std::string stem = "cli-" + std::to_string(++counter);
  const fs::path in = scratch / (stem + ".in"), out = scratch / (stem + ".out"), err = scratch / (stem + ".err");
  std::ofstream(in, std::ios::binary) << stdin_text;

  auto env = boost::this_process::environment();
  env["GHOSTFLOW_URL"] = url;
  if (token.empty())
    env.erase("GHOSTFLOW_TOKEN");
  else
    env["GHOSTFLOW_TOKEN"] = token;
  bp::child child(GHOSTFLOW_CLI_PATH, bp::args(args), env, bp::std_in < in.string(), bp::std_out > out.string(),
                  bp::std_err > err.string());
  CliRun r;
  r.exit_code = wait_bounded(child, deadline);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string schema_violation(const std::string& schema_name, const fs::path& document) {
  const fs::path schema = fs::path(GHOSTFLOW_SOURCE_DIR) / "schema" / schema_name;
  const fs::path report = document.string() + ".violation";
  const std::string program =
      "import json, sys, fastjsonschema\n"
      "try:\n"
      "    fastjsonschema.compile(json.load(open(sys.argv[1])), use_default=False)(json.load(open(sys.argv[2])))\n"
      "except fastjsonschema.JsonSchemaException as e:\n"
      "    print(e.message); sys.exit(1)\n";
  bp::child child("/usr/bin/python3", bp::args({"-c", program, schema.string(), document.string()}),
                  (bp::std_out & bp::std_err) > report.string());
  const int rc = wait_bounded(child, std::chrono::seconds(60));
  return rc == 0 ? "" : "exit " + std::to_string(rc) + ": " + slurp(report);
}

}  // namespace ghostflow::test
