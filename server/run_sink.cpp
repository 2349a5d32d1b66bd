#include "run_sink.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>

namespace ghostflow::server {

namespace {

// Lock-free, so the signal handler may write it.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  g_stop.store(true);
  std::signal(sig, SIG_DFL);
}

std::string time_label(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", t);  // 0.5 -> "0.5"; step*dt round-off disappears
  return buf;
}

}  // namespace

void install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() { return g_stop.load(std::memory_order_relaxed); }

std::string file_stem_of(const std::string& job_name) {
  std::string s = job_name.empty() ? "job" : job_name;
  for (char& c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-' || c == '_';
    if (!ok) c = '_';
  }
  return s;
}

RunSink::RunSink(std::filesystem::path output_dir, std::string file_stem)
    : output_dir_(std::move(output_dir)), file_stem_(std::move(file_stem)) {}

void RunSink::on_snapshot(double t, const std::string& vtk) {
  // A failed run writes its last good state even when it asked for no snapshots.
  std::error_code ec;
  std::filesystem::create_directories(output_dir_, ec);
  const auto path = output_dir_ / (file_stem_ + "_t" + time_label(t) + ".vtk");
  std::ofstream out(path, std::ios::binary);
  out << vtk;
  out.close();
  if (!out) {
    // A lost snapshot is no reason to throw away the run: say so and leave it out of the result
    // (and off the disk: a full disk or the job's file-size limit, RLIMIT_FSIZE, cut it short).
    spdlog::error("could not write snapshot {} (the disk full, or larger than the job's file-size limit)", path.string());
    std::filesystem::remove(path, ec);
    return;
  }
  spdlog::info("snapshot at gd*t = {} -> {}", time_label(t), path.string());
  files_.emplace_back(t, path.string());
}

void RunSink::on_progress(const sim::Progress& p) {
  MemorySink::on_progress(p);
  const auto now = Clock::now();
  if (!started_) {
    // Time the rate from the first step, not from construction (which precedes FFT planning).
    started_ = true;
    last_log_ = now;
    last_log_step_ = p.step;
    if (p.step < p.steps_total) return;
  }
  const double since = std::chrono::duration<double>(now - last_log_).count();
  if (since < 1.0 && p.step < p.steps_total) return;
  // The rate over the last interval: recent speed predicts the rest of the run best.
  const double rate = since > 0 ? double(p.step - last_log_step_) / since : 0.0;
  const double fraction = p.steps_total > 0 ? double(p.step) / double(p.steps_total) : 1.0;
  const double eta_s = rate > 0 ? double(p.steps_total - p.step) / rate : 0.0;
  spdlog::info("gd*t = {:.4f}  {:5.1f} %  step {}/{}  {:.1f} steps/s  ETA {:.0f} s", p.t,
               100.0 * fraction, p.step, p.steps_total, rate, eta_s);
  last_log_ = now;
  last_log_step_ = p.step;
}

}  // namespace ghostflow::server
