#pragma once
// Runs one job's engine in a child process (`ghostflowd job-process`) and relays what it sends
// into the job's StoreSink, so that the daemon alone writes SQLite while a crash, a kill or a
// runaway allocation of the job costs that job only. The child's address space is limited
// (RLIMIT_AS) to what the job's estimate says it needs, with a margin. A stop request is passed on
// as a signal: a cancel stops the child within a step, a shutdown makes it checkpoint first.
#include "jobs/stop_flag.hpp"
#include "jobs/store_sink.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace ghostflow::server {

struct JobProcessRequest {
  std::filesystem::path executable;  // the ghostflowd binary
  nlohmann::json request;            // job_process_protocol.hpp's request line
  std::string resume_state;          // a resumed job's engine state (empty: from t = 0)
  std::function<void(int pid)> started;  // called once the child runs
};

struct JobProcessOutcome {
  std::optional<nlohmann::json> result;  // the result frame, when the child got that far
  std::string what;                      // how it ended, when it ended without one
  int pid = 0;
  // Slurm only (slurm_executor.hpp): cancelled by someone else than the daemon (scancel), or
  // checkpointed and stopped by Slurm before its time limit (to resume, not a cancel).
  bool cancelled_outside = false;
  bool stopped_to_resume = false;
};

JobProcessOutcome run_job_process(const JobProcessRequest& request, StoreSink& sink, const StopFlag& stop);

// RLIMIT_AS for a job whose estimate (api/cost_model) is `estimate` bytes, run with `threads`
// threads: twice the estimate (allocator slack, FFTW's work arrays) plus 1 GiB for the binary,
// its libraries and the checkpoint's copies, plus 256 MiB a thread for its stack and malloc arena
// reservations, which count as address space before they are used.
long long address_space_limit(long long estimate, int threads);

// RLIMIT_FSIZE for a job whose largest file (a VTK snapshot) is estimated at `snapshot_bytes`:
// four times that, and never under 256 MiB (the FFTW wisdom file, a mesh finer than estimated).
long long file_size_limit(long long snapshot_bytes);

}  // namespace ghostflow::server
