#pragma once
// The sink of `ghostflowd run`: keeps the results in memory for the final JSON, writes VTK
// snapshots to files as they come (they are large), logs progress on stderr about once a
// second, and stops the run within one step after SIGINT or SIGTERM.
#include "sim/run/result_sink.hpp"

#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::server {

// Routes SIGINT and SIGTERM to a stop flag that RunSink::cancel_requested() reads. A second
// signal gets the default action, so a stuck run can still be killed from the keyboard.
void install_stop_signals();
bool stop_requested();

class RunSink : public sim::MemorySink {
 public:
  // Snapshots go to output_dir/<file_stem>_t<time>.vtk.
  RunSink(std::filesystem::path output_dir, std::string file_stem);

  void on_snapshot(double t, const std::string& vtk) override;
  void on_progress(const sim::Progress& p) override;
  bool cancel_requested() override { return stop_requested(); }

  // (time, path) of every snapshot written.
  const std::vector<std::pair<double, std::string>>& snapshot_files() const { return files_; }

 protected:
  // A resumed run's files from before its checkpoint.
  void restore_snapshot_files(std::vector<std::pair<double, std::string>> files) { files_ = std::move(files); }
  // A file some other process wrote for this run (the job process, for the daemon's sink).
  void add_snapshot_file(double t, std::string path) { files_.emplace_back(t, std::move(path)); }

 private:
  using Clock = std::chrono::steady_clock;
  std::filesystem::path output_dir_;
  std::string file_stem_;
  std::vector<std::pair<double, std::string>> files_;
  bool started_ = false;
  Clock::time_point last_log_;
  long last_log_step_ = 0;
};

// A job name made safe for a file name: anything but letters, digits, '.', '-' and '_' -> '_'.
std::string file_stem_of(const std::string& job_name);

}  // namespace ghostflow::server
