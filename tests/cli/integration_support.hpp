#pragma once
// A real daemon and the real client, as processes: `ghostflowd serve` on a loopback port chosen by
// the kernel, with its own data directory, and `ghostflow` runs against it with bounded waits.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace ghostflow::test {

struct CliRun {
  int exit_code = -1;  // -1: killed at the deadline
  std::string out, err;
};

// A fresh directory under the system temp dir, removed with this object.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

class Daemon {
 public:
  // Starts `ghostflowd serve --listen 127.0.0.1:0 --data DIR [extra]` and waits (bounded) for
  // DIR/listen.addr (url() is its first line, the TCP address).
  explicit Daemon(std::chrono::seconds startup = std::chrono::seconds(30), const std::vector<std::string>& extra = {});
  // SIGTERM, then SIGKILL if it has not stopped within a few seconds.
  ~Daemon();

  const std::string& url() const { return url_; }
  const std::filesystem::path& data_dir() const { return dir_.path(); }
  std::string log() const;  // the daemon's stderr so far, for failure messages

  // Runs `ghostflow ARGS` with GHOSTFLOW_URL pointing here; `stdin_text` is fed to its stdin.
  CliRun cli(const std::vector<std::string>& args, std::chrono::seconds deadline = std::chrono::seconds(60),
             const std::string& stdin_text = "") const;
  // The same with GHOSTFLOW_TOKEN = `token`.
  CliRun cli_with_token(const std::string& token, const std::vector<std::string>& args) const;
  // `ghostflowd token create --data DIR --user USER` beside the running daemon: its stdout.
  std::string create_token(const std::string& user) const;

 private:
  struct Process;
  TempDir dir_;
  std::unique_ptr<Process> process_;
  std::string url_;
};

// `ghostflow ARGS` with GHOSTFLOW_URL = `url` (for a daemon that is not there), and GHOSTFLOW_TOKEN
// = `token` (unset when empty, whatever the test's own environment holds).
CliRun run_cli(const std::string& url, const std::vector<std::string>& args, std::chrono::seconds deadline,
               const std::filesystem::path& scratch, const std::string& stdin_text = "",
               const std::string& token = "");

// Validates `document` (a file) against a schema of schema/ with Debian's python3-fastjsonschema;
// returns "" when valid, else the validator's message.
std::string schema_violation(const std::string& schema_name, const std::filesystem::path& document);

}  // namespace ghostflow::test
