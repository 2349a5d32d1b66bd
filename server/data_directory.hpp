#pragma once
// The daemon's one data directory and what lives in it:
//   ghostflow.db (+ -wal, -shm)  the SQLite store
//   fftw.wisdom                  FFTW plans measured by earlier jobs
//   snapshots/<job id>/          VTK snapshots of jobs that ask for them
//   listen.addr                  the addresses actually bound, one a line (HOST:PORT with port 0
//                                replaced by the ephemeral port; unix:PATH)
//   ghostflowd.lock              held while a daemon runs: two daemons on one store would each
//                                requeue the other's running jobs
//   cost_model.json              the step-cost constants measured at the first start
// It holds every user's specs and results: it must be this user's alone (0700, files 0600). The
// constructor refuses a directory owned by another user or writable by group or others, and one
// whose files are symbolic links; permissions wider than 0700/0600 (a store made by an older
// version under umask 022) are narrowed, with a warning.
#include <filesystem>
#include <optional>
#include <string>

namespace ghostflow::server {

class DataDirectory {
 public:
  // Creates the directory (0700) if needed, checks it as above and takes the lock; throws
  // std::runtime_error, naming the fix, if another daemon holds it or it cannot be used.
  explicit DataDirectory(const std::filesystem::path& root);
  ~DataDirectory();
  DataDirectory(const DataDirectory&) = delete;
  DataDirectory& operator=(const DataDirectory&) = delete;

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path database() const { return database_in(root_); }
  // The store's file in a data directory, for a tool that must not take the lock
  // (`ghostflowd token`, which works beside a running daemon).
  static std::filesystem::path database_in(const std::filesystem::path& root) { return root / "ghostflow.db"; }
  // Why `dir` may not hold the daemon's data or a Slurm directory (another user's, writable by
  // group or others, not a directory), with the command that fixes it; nullopt when it may.
  static std::optional<std::string> ownership_problem(const std::filesystem::path& dir);
  std::filesystem::path wisdom() const { return root_ / "fftw.wisdom"; }
  std::filesystem::path snapshots() const { return root_ / "snapshots"; }
  std::filesystem::path listen_address() const { return root_ / "listen.addr"; }

  // Written to a temporary and renamed, so a reader never sees half a line.
  void write_listen_address(const std::string& lines) const;
  void remove_listen_address() const;

 private:
  std::filesystem::path root_;
  int lock_fd_ = -1;
};

}  // namespace ghostflow::server
