#pragma once
// The options of `ghostflowd serve`, each declared once (flag, default, help) in
// add_serve_options(); the same declarations read the --config file.
#include "admission/server_limits.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ghostflow::server {

struct ServeOptions {
  std::vector<std::string> listen = {"127.0.0.1:8787"};  // HOST:PORT and unix:PATH, one or more
  std::string socket_group;  // the group of a unix: socket's file; "": the daemon's own
  std::string data_dir = "ghostflow-data";
  int workers = 0;          // 0: max(1, cores / 2)
  int threads_per_job = 0;  // 0: max(1, cores / workers)
  ServerLimits limits;
  int max_connections = 256;            // open at once, all clients together; more: 503
  int max_connections_per_client = 32;  // open at once from one client address (or uid); more: 503
  long long max_reply_memory = 256LL << 20;  // heavy answers held in memory at once, all clients together
  int retain_days = 0;                  // finished jobs older than this are deleted; 0: kept for ever
  int max_attempts = 2;                 // a job lost this many times to unclean stops fails (worker_crashed)
  double checkpoint_every = 60;         // seconds between a running job's checkpoints; 0: only at shutdown
  long long job_memory_limit = 0;       // a job process's address space; 0: from its estimate
  bool in_process_jobs = false;         // run jobs in the worker threads instead of child processes
  std::string executor = "local";       // local (child processes) or slurm (sbatch, jobs/slurm_executor.hpp)
  std::string slurm_dir;                // shared with the compute nodes; required by --executor slurm
  std::string slurm_partition;
  std::string slurm_account;
  std::vector<std::string> slurm_extra;  // more sbatch arguments
  std::string auth;  // required, tokens-if-any or off; "": required beyond loopback, tokens-if-any on it
  std::string log_level = "info";
  bool print_config = false;  // print the effective options as a config file and exit
};

// `cores`: std::thread::hardware_concurrency(), shown in the help next to the defaults it gives.
void add_serve_options(CLI::App& serve, ServeOptions& options, unsigned cores);
// Fills in workers and threads_per_job that were left at 0.
void resolve_thread_defaults(ServeOptions& options, unsigned cores);

}  // namespace ghostflow::server
