#include "job_process_command.hpp"

#include "jobs/job_process_protocol.hpp"
#include "jobs/wisdom_file.hpp"
#include "run_sink.hpp"
#include "sim/run/simulation.hpp"
#include "spec/job_spec.hpp"
#include "wire/result_json.hpp"

#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <csignal>
#include <iostream>
#include <iterator>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;
namespace jp = job_process;

std::atomic<bool> g_checkpoint_and_stop{false};

extern "C" void on_checkpoint_signal(int) { g_checkpoint_and_stop.store(true); }

// Forwards everything to the daemon as it comes, and keeps it for the result JSON (which, for a
// resumed run, also holds what was produced before the checkpoint).
class PipeSink : public RunSink {
 public:
  PipeSink(std::filesystem::path dir, std::string stem, double checkpoint_every_s)
      : RunSink(std::move(dir), std::move(stem)), checkpoint_every_s_(checkpoint_every_s) {}

  void on_sample(const sim::Sample& s) override {
    MemorySink::on_sample(s);
    send(jp::Kind::sample, jp::to_json(s).dump());
  }
  void on_histogram(double t, const sim::StrainHistogram& h) override {
    MemorySink::on_histogram(t, h);
    send(jp::Kind::histogram, jp::to_json(t, h).dump());
  }
  void on_profile(const sim::Profile& p) override {
    MemorySink::on_profile(p);
    send(jp::Kind::profile, jp::to_json(p).dump());
  }
  void on_snapshot(double t, const std::string& vtk) override {
    const std::size_t before = snapshot_files().size();
    RunSink::on_snapshot(t, vtk);
    if (snapshot_files().size() > before)
      send(jp::Kind::snapshot, json{{"t", t}, {"file", snapshot_files().back().second}}.dump());
  }
  void on_progress(const sim::Progress& p) override {
    MemorySink::on_progress(p);
    // The daemon batches its writes; a frame per step is cheap beside a step, but no need for more
    // than a few a second.
    const auto now = Clock::now();
    if (now - last_progress_sent_ >= std::chrono::milliseconds(100) || p.step == p.steps_total) {
      last_progress_sent_ = now;
      send(jp::Kind::progress, jp::to_json(p).dump());
    }
  }
  bool cancel_requested() override { return stop_requested() || g_checkpoint_and_stop.load() || lost_daemon_; }
  bool checkpoint_due(bool stopping) override {
    if (stopping) return g_checkpoint_and_stop.load();
    return checkpoint_every_s_ > 0 &&
           std::chrono::duration<double>(Clock::now() - last_checkpoint_).count() >= checkpoint_every_s_;
  }
  // The progress of the last step taken, which the rate limit above may not have sent yet.
  void send_last_progress() { send(jp::Kind::progress, jp::to_json(last_progress).dump()); }
  void on_checkpoint(const sim::Checkpoint& c) override {
    // The last progress first, so that the daemon stores the checkpoint with the step it is at.
    send_last_progress();
    send(jp::Kind::checkpoint, jp::checkpoint_payload(c));
    last_checkpoint_ = Clock::now();
  }

  // What a resumed run had produced before its checkpoint: kept for the result, not sent again.
  void restore(const json& prior) {
    for (const auto& s : prior.at("samples")) MemorySink::on_sample(jp::sample_of(s));
    for (const auto& h : prior.at("histograms")) {
      auto [t, hist] = jp::histogram_of(h);
      MemorySink::on_histogram(t, hist);
    }
    for (const auto& p : prior.at("profiles")) MemorySink::on_profile(jp::profile_of(p));
    restore_snapshot_files(prior.at("snapshots").get<std::vector<std::pair<double, std::string>>>());
  }

  void send(jp::Kind kind, const std::string& payload) {
    // The daemon gone (its pipe closed) means nobody will store this run: stop it.
    if (!jp::write_frame(STDOUT_FILENO, kind, payload)) lost_daemon_ = true;
  }
  bool lost_daemon() const { return lost_daemon_; }

 private:
  using Clock = std::chrono::steady_clock;
  double checkpoint_every_s_;
  Clock::time_point last_checkpoint_ = Clock::now();
  Clock::time_point last_progress_sent_{};
  bool lost_daemon_ = false;
};

void limit_address_space(long long bytes) {
  if (bytes <= 0) return;
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of shadow address space up front: under any limit a job
  // could live in, its allocator fails at once. The sanitizer build
  // (docs/operations.md#fuzzing-and-sanitizers) runs its job processes without one.
  spdlog::info("job-process: no RLIMIT_AS under AddressSanitizer (asked for {} bytes)", bytes);
  return;
#endif
  const rlimit limit{rlim_t(bytes), rlim_t(bytes)};
  if (::setrlimit(RLIMIT_AS, &limit) != 0) spdlog::warn("job-process: setrlimit(RLIMIT_AS) failed");
}

// No file this process writes may pass `bytes`: a write past it fails with EFBIG (SIGXFSZ is
// ignored), and the snapshot it was for is left out (run_sink.cpp), instead of filling the disk.
void limit_file_size(long long bytes) {
  if (bytes <= 0) return;
  std::signal(SIGXFSZ, SIG_IGN);
  const rlimit limit{rlim_t(bytes), rlim_t(bytes)};
  if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) spdlog::warn("job-process: setrlimit(RLIMIT_FSIZE) failed");
}

}  // namespace

int job_process_command(long daemon_pid) {
  // A daemon killed outright (SIGKILL) takes its job processes with it: the next daemon resumes
  // the job from its checkpoint, and must not find the old run still going.
  // A Slurm job's (jobs/slurm_executor.hpp) parent is slurmstepd, and its daemon is elsewhere.
  if (std::getenv("GHOSTFLOW_DETACHED_JOB") == nullptr) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    // The daemon died before prctl took effect: this process now belongs to a reaper. The daemon
    // says who it is, since a daemon that is PID 1 (a container's) is a parent of pid 1 too.
    if (daemon_pid <= 0 || ::getppid() != pid_t(daemon_pid)) {
      spdlog::error("job-process: not a child of the daemon (pid {}; parent {}): it has gone", daemon_pid, ::getppid());
      return 2;
    }
  }
  // Nothing of the daemon's but the three standard streams: no listening socket, no database.
  ::close_range(3, ~0U, 0);
  // A daemon that dies otherwise takes the pipe with it: writes then fail instead of killing us.
  std::signal(SIGPIPE, SIG_IGN);
  install_stop_signals();
  // Ctrl-C in the daemon's terminal reaches its whole process group: the daemon then stops its
  // jobs with a checkpoint (SIGUSR1), which a SIGINT taken as a cancel would pre-empt.
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGUSR1, on_checkpoint_signal);

  const std::string input((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  const auto eol = input.find('\n');
  json request;
  sim::Scene scene;
  try {
    request = json::parse(input.substr(0, eol));
    scene = spec::parse_job(request.at("spec"));
    scene.numerics.threads = request.at("threads").get<int>();
  } catch (const std::exception& e) {
    spdlog::error("job-process: unreadable request: {}", e.what());
    return 2;
  }
  limit_address_space(request.value("address_space_limit", 0LL));
  limit_file_size(request.value("file_size_limit", 0LL));

  PipeSink sink(request.at("snapshot_dir").get<std::string>(), request.at("file_stem").get<std::string>(),
                request.value("checkpoint_every_s", 0.0));
  std::optional<sim::Checkpoint> resume;
  if (request.contains("resume")) {
    sink.restore(request.at("prior"));
    resume = sim::Checkpoint{request["resume"].at("step").get<long>(), request["resume"].at("t").get<double>(),
                             eol == std::string::npos ? std::string() : input.substr(eol + 1)};
  }
  // The plans are made here: with the wisdom of earlier jobs a grid seen before skips FFTW's
  // measurements, and what this job measured is there for the next ones.
  const std::string wisdom = request.value("wisdom_file", std::string());
  if (!wisdom.empty()) load_wisdom(wisdom);
  const sim::RunSummary summary = sim::run_simulation_reporting_errors(scene, sink, resume ? &*resume : nullptr);
  const json result = wire::result_json(request.at("job_id").get<std::string>(), request.at("normalised"), summary,
                                        sink, sink.snapshot_files());
  // The job's stored progress ends where the run did (a cancel names its step in the error).
  sink.send_last_progress();
  sink.send(jp::Kind::result, result.dump(-1, ' ', false, json::error_handler_t::replace));
  if (!wisdom.empty()) save_wisdom(wisdom, "job" + request.at("job_id").get<std::string>());
  return 0;
}

}  // namespace ghostflow::server
