#include "jobs/store_sink.hpp"

#include "jobs/job_process_protocol.hpp"
#include "store/output_tables.hpp"
#include "store/unix_time.hpp"
#include "wire/job_progress.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

StoreSink::StoreSink(JobStore& store, long long job_id, double t_end, long steps_total,
                     std::filesystem::path snapshot_dir, std::string file_stem, const StopFlag& stop,
                     FlushPolicy policy)
    : RunSink(std::move(snapshot_dir), std::move(file_stem)),
      store_(store),
      job_id_(job_id),
      t_end_(t_end),
      stop_(stop),
      policy_(policy),
      retry_(job_id, "outputs") {
  last_progress.steps_total = steps_total;
}

void StoreSink::on_sample(const sim::Sample& s) {
  if (keep_outputs_) MemorySink::on_sample(s);
  pending_.samples.push_back({sample_seq_++, s.t, json(s.values).dump()});
  maybe_flush();
}

void StoreSink::on_histogram(double t, const sim::StrainHistogram& h) {
  if (keep_outputs_) MemorySink::on_histogram(t, h);
  pending_.histograms.push_back(
      {histogram_seq_++, t, h.bin_width, json(h.centres).dump(), json(h.weights).dump(), h.capsule});
  maybe_flush();
}

void StoreSink::on_profile(const sim::Profile& p) {
  if (keep_outputs_) MemorySink::on_profile(p);
  pending_.profiles.push_back({profile_seq_++, p.t, job_process::loops_json(p.loops).dump(), p.capsule});
  maybe_flush();
}

void StoreSink::on_progress(const sim::Progress& p) {
  MemorySink::on_progress(p);  // not RunSink's: the daemon logs per job, not per second
  const auto now = Clock::now();
  if (!stepping_) {
    // The rate counts from the first step, not from construction (FFT planning comes first).
    stepping_ = true;
    rate_mark_ = now;
    rate_mark_step_ = p.step;
  }
  dirty_ = true;
  maybe_flush();
}

void StoreSink::update_rate(Clock::time_point now) {
  const double window = seconds(now - rate_mark_);
  // The rate over the last flush interval: recent speed predicts the rest of the run best. A
  // window too short to time (a flush forced by the sample count) keeps the last rate.
  if (window < 0.2 && steps_per_s_ > 0) return;
  if (window > 0) steps_per_s_ = double(last_progress.step - rate_mark_step_) / window;
  rate_mark_ = now;
  rate_mark_step_ = last_progress.step;
}

void StoreSink::maybe_flush() {
  const auto now = Clock::now();
  if (!retry_.due(now)) return;  // the store refused the last write: wait out its back-off
  const bool by_count = pending_.samples.size() >= policy_.batch_samples;
  const bool by_time = seconds(now - last_flush_) >= policy_.batch_interval_s && (dirty_ || !pending_.empty());
  if (by_count || by_time) flush();
}

void StoreSink::flush() {
  const auto now = Clock::now();
  if (stepping_) update_rate(now);
  const bool written = retry_.attempt([&] {
    if (pending_checkpoint_)
      store_.write_checkpoint(job_id_, pending_, progress_json(), *pending_checkpoint_);
    else
      store_.write_outputs(job_id_, pending_, progress_json());
  });
  if (!written) return;  // kept, and tried again after the back-off
  pending_.clear();
  pending_checkpoint_.reset();
  dirty_ = false;
  last_flush_ = now;
}

void StoreSink::retry_pending() {
  if (retry_.failing() && retry_.due(Clock::now())) flush();
}

bool StoreSink::backlogged() const {
  return retry_.failing() && (pending_checkpoint_ || pending_.samples.size() >= kept_samples_while_failing);
}

bool StoreSink::checkpoint_due(bool stopping) {
  if (stopping) return stop_.checkpoint_first();
  return policy_.checkpoint_every_s > 0 && seconds(Clock::now() - last_checkpoint_) >= policy_.checkpoint_every_s;
}

void StoreSink::on_checkpoint(const sim::Checkpoint& c) { take_checkpoint(sim::Checkpoint(c)); }

void StoreSink::take_checkpoint(sim::Checkpoint&& c) {
  // Written with the outputs so far in one transaction; one the store refuses waits, replaced by
  // a later one if it comes first (outputs past a checkpoint are dropped when a job resumes).
  pending_checkpoint_ = CheckpointRecord{.step = c.step,
                                         .t = c.t,
                                         .sample_seq = sample_seq_,
                                         .histogram_seq = histogram_seq_,
                                         .profile_seq = profile_seq_,
                                         .snapshots = json(snapshot_files()).dump(),
                                         .state = std::move(c.state),
                                         .written_at = unix_now()};
  last_checkpoint_ = Clock::now();
  flush();
}

void StoreSink::resume_from(const CheckpointRecord& c) {
  Database& db = store_.db();
  for (const SampleRow& row : read_samples(db, job_id_, -1, c.sample_seq)) {
    sim::Sample s;
    s.t = row.t;
    s.values = json::parse(row.values_json).get<std::map<std::string, double>>();
    MemorySink::on_sample(s);
  }
  for (const HistogramRow& row : read_histograms(db, job_id_, -1, c.histogram_seq)) {
    sim::StrainHistogram h;
    h.bin_width = row.bin_width;
    h.centres = json::parse(row.centres).get<std::vector<double>>();
    h.weights = json::parse(row.weights).get<std::vector<double>>();
    h.capsule = row.capsule;
    MemorySink::on_histogram(row.t, h);
  }
  for (const ProfileRow& row : read_profiles(db, job_id_, -1, c.profile_seq)) {
    sim::Profile p;
    p.t = row.t;
    p.capsule = row.capsule;
    p.loops = job_process::loops_of(json::parse(row.loops));
    MemorySink::on_profile(p);
  }
  // Its progress is the checkpoint's until the job process reports a step: never back to 0.
  last_progress.step = c.step;
  last_progress.t = c.t;
  sample_seq_ = c.sample_seq;
  histogram_seq_ = c.histogram_seq;
  profile_seq_ = c.profile_seq;
  restore_snapshot_files(json::parse(c.snapshots).get<std::vector<std::pair<double, std::string>>>());
}

void StoreSink::stop_keeping_outputs() {
  keep_outputs_ = false;
  samples = {};
  histograms = {};
  profiles = {};
}

OutputBatch StoreSink::take_pending() {
  if (stepping_) update_rate(Clock::now());
  OutputBatch out = std::move(pending_);
  pending_.clear();
  pending_checkpoint_.reset();
  return out;
}

std::string StoreSink::progress_json() const {
  const auto& p = last_progress;
  wire::JobProgress out{p.step, p.steps_total, p.t, t_end_, p.steps_total > 0 ? double(p.step) / double(p.steps_total) : 0.0,
                        p.wall_s};
  if (steps_per_s_ > 0 && std::isfinite(steps_per_s_)) {
    out.steps_per_s = steps_per_s_;
    out.eta_s = double(p.steps_total - p.step) / steps_per_s_;
  }
  // After the job's own steps, its companion (outputs.error_estimate): t stays at the job's end.
  out.companion_t = p.companion_t;
  return wire::to_json(out).dump();
}

}  // namespace ghostflow::server
