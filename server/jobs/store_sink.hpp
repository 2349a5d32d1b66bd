#pragma once
// The sink of a job run by the daemon: keeps everything in memory for the final result JSON (as
// `ghostflowd run` does, snapshots to files included) and writes samples, histograms, profiles
// and progress to the store in batched transactions from the worker thread, every
// `batch_samples` samples or `batch_interval_s` seconds, whichever comes first, so that storage
// never dominates a step. A write the store refuses (disk full, locked) is not the job's fault:
// its outputs stay pending and the write is tried again (jobs/store_retry.hpp) while the run goes
// on; past a backlog bound the relay stops reading the job process, which pauses it. Progress JSON:
//   {"step", "steps_total", "t" (gamma_dot t), "t_end", "fraction", "steps_per_s", "eta_s", "wall_s"}
#include "jobs/stop_flag.hpp"
#include "jobs/store_retry.hpp"
#include "run_sink.hpp"
#include "store/job_store.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

namespace ghostflow::server {

struct FlushPolicy {
  std::size_t batch_samples = 50;
  double batch_interval_s = 1.0;
  // A checkpoint at least this often (seconds of the run; 0: none), and always when the daemon
  // stops it (shutdown), so that it resumes where it stopped.
  double checkpoint_every_s = 0;
};

class StoreSink : public RunSink {
 public:
  // `t_end` and `steps_total`: the job's time.end and step count, for the progress report (the
  // engine's first progress comes only after the first step).
  StoreSink(JobStore& store, long long job_id, double t_end, long steps_total, std::filesystem::path snapshot_dir,
            std::string file_stem, const StopFlag& stop, FlushPolicy policy = {});

  void on_sample(const sim::Sample& s) override;
  void on_histogram(double t, const sim::StrainHistogram& h) override;
  void on_profile(const sim::Profile& p) override;
  void on_progress(const sim::Progress& p) override;
  bool cancel_requested() override { return stop_.requested(); }
  bool checkpoint_due(bool stopping) override;
  // Writes the outputs so far, the progress and the engine's state in one transaction.
  void on_checkpoint(const sim::Checkpoint& c) override;
  // The same for a checkpoint the relay has read (its state taken, not copied).
  void take_checkpoint(sim::Checkpoint&& c);

  // A job resuming from `c`: what it had stored before (read back for the final result) and the
  // seq it goes on from, as if this sink had received all of it.
  void resume_from(const CheckpointRecord& c);
  // From now on outputs go to the store only, and those held are let go: for a job whose result
  // JSON is built elsewhere (by its job process), so that the daemon does not hold every sample in
  // memory as well as in SQLite.
  void stop_keeping_outputs();
  // A VTK file the job process wrote.
  void note_snapshot_file(double t, std::string path) { add_snapshot_file(t, std::move(path)); }

  // What has not been written yet, and the progress as of now: for JobStore::finish, which
  // writes them in the same transaction as the terminal status (a checkpoint not yet written goes:
  // a finished job has none).
  OutputBatch take_pending();
  std::string progress_json() const;

  // A write the store refused is tried again when its back-off has passed (the relay calls this
  // between reads, so that a job that sends nothing still gets its outputs stored).
  void retry_pending();
  // The store is failing and this much is waiting (kept_samples_while_failing samples, or a
  // checkpoint): the job process should be paused until it is written.
  bool backlogged() const;
  static constexpr std::size_t kept_samples_while_failing = 20000;

 private:
  using Clock = std::chrono::steady_clock;
  void maybe_flush();
  void flush();
  void update_rate(Clock::time_point now);

  JobStore& store_;
  long long job_id_;
  double t_end_;
  const StopFlag& stop_;
  FlushPolicy policy_;
  OutputBatch pending_;
  std::optional<CheckpointRecord> pending_checkpoint_;  // the latest, while the store refuses it
  StoreRetry retry_;
  long long sample_seq_ = 0, histogram_seq_ = 0, profile_seq_ = 0;
  bool stepping_ = false;
  bool dirty_ = false;  // progress has moved since the last flush
  bool keep_outputs_ = true;
  Clock::time_point last_flush_ = Clock::now();
  Clock::time_point last_checkpoint_ = Clock::now();
  Clock::time_point rate_mark_;
  long rate_mark_step_ = 0;
  double steps_per_s_ = 0;
};

}  // namespace ghostflow::server
