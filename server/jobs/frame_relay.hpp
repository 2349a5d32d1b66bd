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
  // The job checkpointed and then sent its result, with no step between: a checkpoint-and-stop.
  bool checkpoint_just_before_result() const { return checkpoint_last_before_result_; }

 private:
  StoreSink& sink_;
  job_process::FrameReader reader_;
  std::optional<nlohmann::json> result_;
  bool last_was_checkpoint_ = false;
  bool checkpoint_last_before_result_ = false;
};

}  // namespace ghostflow::server
