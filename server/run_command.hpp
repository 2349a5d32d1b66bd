#pragma once
// `ghostflowd run JOB.json`: validate a job, run it in this process, print its result JSON.
#include <string>

namespace ghostflow::server {

struct RunOptions {
  std::string job_file;          // path, or "-" for stdin
  int threads = 0;               // > 0 overrides numerics.threads
  std::string output_dir = ".";  // where VTK snapshots go
};

// Exit status: 0 succeeded, 1 failed or cancelled, 2 the job could not be read or is invalid.
int run_command(const RunOptions& options);

}  // namespace ghostflow::server
