#pragma once
// The real ghostflowd binary (GHOSTFLOWD_PATH), started by the tests on an ephemeral loopback port
// with a data directory of their own, and stopped however a test needs: SIGTERM (clean shutdown),
// SIGKILL (a crash), or by the destructor if a test fails half-way.
#include "http_client.hpp"

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ghostflow::test {

// A fresh directory under the system temp dir, removed with everything in it at the end.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

class Daemon {
 public:
  // `ghostflowd serve --listen 127.0.0.1:0 --data DIR --log-level debug [--threads-per-job 1]
  // <extra_args>`, stderr appended to DIR/daemon.log; waits (bounded) for DIR/listen.addr and
  // reads the port from it.
  // `launcher`: a command that runs the daemon (e.g. unshare --pid --fork: PID 1 of a namespace);
  // `log_file`: where its stderr goes instead of DIR/daemon.log (a data directory on a disk the
  // test fills up).
  explicit Daemon(std::filesystem::path data_dir, std::vector<std::string> extra_args = {},
                  std::vector<std::string> launcher = {}, std::filesystem::path log_file = {});
  ~Daemon();
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  unsigned short port() const { return port_; }
  pid_t pid() const { return pid_; }  // the daemon's, or its launcher's
  HttpResponse get(const std::string& target) const;
  HttpResponse post(const std::string& target, const std::string& body = "") const;

  HttpResponse del(const std::string& target) const;  // DELETE

  // SIGTERM; waits for the exit and returns the exit status (-1: it had to be killed).
  int stop();
  // SIGTERM without waiting: the test goes on talking to the daemon while it shuts down; then
  // wait_exit_status() (not stop(): a second SIGTERM after the daemon's signal handler is gone
  // would kill it).
  void terminate();
  int wait_exit_status();
  // SIGKILL: the daemon dies mid-step, as in a crash or an OOM kill.
  void kill_hard();
  bool running() const { return pid_ > 0; }
  std::string log() const;  // everything the daemon wrote to stderr, for failure messages

 private:
  bool wait_exit(std::chrono::milliseconds timeout, int& status);
  std::filesystem::path data_;
  std::filesystem::path log_file_;
  pid_t pid_ = -1;
  unsigned short port_ = 0;
};

// Polls `done` every `interval` until it returns true or `timeout` passes; returns its last value.
bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                std::chrono::milliseconds interval = std::chrono::milliseconds(20));

}  // namespace ghostflow::test
