#pragma once
// The daemon's side of a job process's frames (job_process_protocol.hpp), wherever the bytes come
// from: the child's stdout pipe (job_process.hpp) or a file on a shared directory that a Slurm job
// writes (slurm_executor.hpp). Each complete frame goes into the job's StoreSink as it arrives; the
// result frame is kept for the caller.
#include "jobs/job_process_protocol.hpp"
#include "jobs/store_sink.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace ghostflow::server {

class FrameRelay {
 public:
  explicit FrameRelay(StoreSink& sink) : sink_(sink) {}
  // Bytes as read; throws (what the job sent cannot be read) on a broken frame.
  void feed(const char* data, std::size_t n);
  const std::optional<nlohmann::json>& result() const { return result_; }
  // The job checkpointed and then sent its result, with no step between (progress frames aside):
  // a checkpoint-and-stop.
  bool checkpoint_just_before_result() const { return checkpoint_last_before_result_; }
  // Tries again a store write that was refused, when its back-off has passed; true while the
  // store still refuses and the backlog is full: read no more of the job's frames until then
  // (a job process blocks on its pipe: it is paused).
  bool store_backlogged() {
    sink_.retry_pending();
    return sink_.backlogged();
  }

  // Replaying a job's frames from their beginning when the store already holds them up to its
  // checkpoint at `step` (a daemon reattaching to a Slurm job it lost sight of): every frame up
  // to and including that checkpoint's is read but not delivered, so that nothing is stored
  // twice. A result that comes while still skipping is not taken either (the frames and the
  // store disagree: the job is treated as lost and resumes from the store's checkpoint).
  void skip_through_checkpoint(long step) { skip_through_ = step; }
  bool skipping() const { return skip_through_.has_value(); }

 private:
  StoreSink& sink_;
  job_process::FrameReader reader_;
  std::optional<nlohmann::json> result_;
  std::optional<long> skip_through_;
  bool last_was_checkpoint_ = false;
  bool checkpoint_last_before_result_ = false;
};

}  // namespace ghostflow::server
