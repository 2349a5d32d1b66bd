#include "serve_options.hpp"

#include <algorithm>

namespace ghostflow::server {

namespace {

int default_workers(unsigned cores) { return std::max(1, int(cores) / 2); }
int default_threads(unsigned cores, int workers) { return std::max(1, int(cores) / std::max(1, workers)); }

}  // namespace

void resolve_thread_defaults(ServeOptions& o, unsigned cores) {
  if (o.workers <= 0) o.workers = default_workers(cores);
  if (o.threads_per_job <= 0) o.threads_per_job = default_threads(cores, o.workers);
  if (o.limits.max_running_per_user <= 0) o.limits.max_running_per_user = std::max(1, o.workers / 2);
}

void add_serve_options(CLI::App& serve, ServeOptions& o, unsigned cores) {
  const std::string c = std::to_string(cores);
  serve.set_config("--config", "", "read options from this file (TOML or INI, keys are the long option names: "
                                   "workers = 2); flags given on the command line win; --print-config writes one");
  serve.add_option("--listen", o.listen,
                   "HOST:PORT to listen on (port 0 takes a free port), or unix:PATH, a Unix socket for this "
                   "machine's users: each is known by their uid (their own jobs, quotas and connection cap), no "
                   "token needed. May be given more than once; what was bound is written to <data>/listen.addr")
      ->capture_default_str()
      ->take_all();
  serve.add_option("--socket-group", o.socket_group,
                   "the group of a unix: socket's file (made 0660): the local users who may connect. Default: the "
                   "daemon's own group");
  serve.add_option("--data", o.data_dir, "data directory: SQLite store ghostflow.db, FFTW wisdom, snapshots")
      ->capture_default_str();
  serve.add_option("--workers", o.workers,
                   "jobs run at the same time; 0: max(1, cores/2) = " + std::to_string(default_workers(cores)) +
                       " here (cores = " + c + ")")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  serve.add_option("--threads-per-job", o.threads_per_job,
                   "FFTW and loop threads of each job; 0: max(1, cores/workers) = " +
                       std::to_string(default_threads(cores, default_workers(cores))) +
                       " here with the default workers. A job's numerics.threads may ask for fewer")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  serve.add_option("--max-body", o.limits.max_body_bytes, "largest request body in bytes; larger: 413")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1024), std::size_t(1) << 30));
  serve.add_option("--max-grid", o.limits.max_grid, "largest domain.grid accepted; larger: 422")
      ->capture_default_str()
      ->check(CLI::Range(8, 512));
  serve.add_option("--max-mesh-n", o.limits.max_mesh_n, "largest capsule.mesh.n accepted; larger: 422")
      ->capture_default_str()
      ->check(CLI::Range(2, 160));
  serve.add_option("--max-steps", o.limits.max_steps, "most time steps (time.end/time.dt) of one job; more: 422")
      ->capture_default_str()
      ->check(CLI::Range(1.0, spec::max_steps));
  serve.add_option("--max-queue", o.limits.max_queue, "most queued jobs; more: 503 queue_full")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 10000000LL));
  serve.add_option("--max-job-memory", o.limits.max_job_memory,
                   "most memory one job may need (fluid + mesh + outputs, estimated; 512M, 4G, ...); more: 422. "
                   "Default: the budget")
      ->transform(CLI::AsSizeValue(false))
      ->check(CLI::Range(0LL, 1LL << 50));
  serve.add_option("--memory-budget", o.limits.memory_budget,
                   "memory all running jobs together may need; a queued job waits until its estimate fits. "
                   "Default: 3/4 of this machine's memory")
      ->transform(CLI::AsSizeValue(false))
      ->check(CLI::Range(0LL, 1LL << 50));
  serve.add_option("--max-jobs-per-user", o.limits.max_jobs_per_user,
                   "most jobs one token user (not an admin) may have queued and running, a sweep's children each "
                   "counted; more: 429 quota_exceeded")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 10000000LL));
  serve.add_option("--max-stored-per-user", o.limits.max_stored_per_user,
                   "most disk one token user (not an admin) may keep: store rows, snapshots and checkpoints of all "
                   "their jobs, finished ones included (20G, 500M, ...); a submission whose estimate would pass it: "
                   "507 storage_quota_exceeded. Default: a quarter of the data directory's disk")
      ->transform(CLI::AsSizeValue(false))
      ->check(CLI::Range(0LL, 1LL << 60));
  serve.add_option("--min-free-disk", o.limits.min_free_disk,
                   "free space the data directory's disk keeps: below it no job starts and submissions get 503 "
                   "insufficient_storage (running jobs go on; a store write the full disk refuses waits, it fails "
                   "nothing); 0: no floor")
      ->transform(CLI::AsSizeValue(false))
      ->default_str("1G")
      ->check(CLI::Range(0LL, 1LL << 60));
  serve.add_option("--max-priority-per-user", o.limits.max_priority_per_user,
                   "highest priority a token user (not an admin) may ask for; higher: 422 limit_exceeded")
      ->capture_default_str()
      ->check(CLI::Range(-1000, 1000));
  serve.add_option("--max-running-per-user", o.limits.max_running_per_user,
                   "most workers one user may hold while another user's job waits (the queue takes users in turn "
                   "at equal priority anyway); 0: half of --workers, at least 1")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  serve.add_option("--max-job-wall", o.limits.max_job_wall_s,
                   "seconds one run of a job may take: past it the job stops after a checkpoint and fails with "
                   "wall_time_exceeded (its outputs so far kept); 0: no limit. Under --executor slurm the cluster's "
                   "time limit applies too")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e8));
  serve.add_option("--max-connections", o.max_connections,
                   "most connections open at once, all clients together; more: 503 too_many_connections")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  serve.add_option("--max-connections-per-client", o.max_connections_per_client,
                   "most connections open at once from one client address (over a unix: socket, one uid); more: 503 "
                   "too_many_connections")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  serve.add_option("--max-reply-memory", o.max_reply_memory,
                   "memory the heavy answers (results, series, sweep tables) may hold at once until their clients "
                   "have taken them, all clients together; past it an answer waits up to 10 s, then 503 server_busy")
      ->transform(CLI::AsSizeValue(false))
      ->default_str("256M")
      ->check(CLI::Range(1LL << 20, 1LL << 50));
  serve.add_option("--max-attempts", o.max_attempts,
                   "a job lost this many times (its process crashed or was killed, its Slurm job ended without a "
                   "result, or the daemon stopped uncleanly while it ran) fails with worker_crashed instead of being "
                   "queued again")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  serve.add_option("--checkpoint-every", o.checkpoint_every,
                   "seconds between the checkpoints of a running job, from which it resumes after a crash or a "
                   "restart (it always checkpoints when the daemon stops it); 0: only then")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 86400.0));
  serve.add_option("--job-memory-limit", o.job_memory_limit,
                   "address-space limit of each job's process (RLIMIT_AS); a job that needs more fails with "
                   "out_of_memory. Default: from the job's memory estimate, with a margin")
      ->transform(CLI::AsSizeValue(false))
      ->check(CLI::Range(0LL, 1LL << 50));
  serve.add_flag("--in-process-jobs", o.in_process_jobs,
                 "run jobs in the daemon's worker threads instead of a child process each (a crashing job then "
                 "takes the daemon down with it)");
  serve.add_option("--executor", o.executor,
                   "where job processes run: local (children of the daemon) or slurm (one sbatch job each; "
                   "needs --slurm-dir; docs/operations.md#running-on-a-cluster)")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "slurm"}));
  serve.add_option("--slurm-dir", o.slurm_dir,
                   "with --executor slurm: a directory the login node and the compute nodes share, where each job's "
                   "request and frames go (<dir>/<job id>/)");
  serve.add_option("--slurm-partition", o.slurm_partition, "with --executor slurm: sbatch --partition (default: the cluster's)");
  serve.add_option("--slurm-account", o.slurm_account, "with --executor slurm: sbatch --account (default: the user's)");
  serve.add_option("--slurm-extra", o.slurm_extra,
                   "with --executor slurm: one more sbatch argument (e.g. --slurm-extra=--qos=long); may be repeated");
  serve.add_option("--retain-days", o.retain_days,
                   "delete finished jobs (rows, outputs, snapshots) this many days after they ended, at start "
                   "and every hour; 0: keep them for ever")
      ->capture_default_str()
      ->check(CLI::Range(0, 36500));
  serve.add_option("--auth", o.auth,
                   "when API requests need a bearer token: required (always, tokens or not), tokens-if-any (once a "
                   "token was ever created in this store: revoking the last one locks the API, it does not open it) "
                   "or off (never: anyone who reaches the daemon may use all of it). Default: required beyond "
                   "loopback, tokens-if-any on it")
      ->check(CLI::IsMember({"required", "tokens-if-any", "off"}));
  serve.add_option("--log-level", o.log_level, "trace, debug, info, warn or error (logs go to stderr)")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  serve.add_flag("--print-config", o.print_config, "print these options (with the values given) as a config file, and exit")
      ->configurable(false);
  serve.footer(
      "The daemon keeps every job, its progress and its outputs in <data>/ghostflow.db: results survive a\n"
      "restart, and a job that was running when the daemon died resumes from its last checkpoint\n"
      "(--checkpoint-every; from the start if it had none). SIGTERM or Ctrl-C stops it cleanly: answers\n"
      "being sent are finished, running jobs are queued again for the next start. DELETE /v1/jobs/ID removes a job that is not running, with its outputs and files.\n"
      "Once a token was created ('ghostflowd token create'), or when listening beyond loopback, every API\n"
      "request but GET /v1/health needs 'Authorization: Bearer TOKEN' (401 without), also after every\n"
      "token is revoked (--auth says otherwise).\n"
      "\n"
      "Examples:\n"
      "  ghostflowd serve                                  # 127.0.0.1:8787, ./ghostflow-data\n"
      "  ghostflowd serve --data /srv/ghostflow --workers 2 --threads-per-job 8\n"
      "  ghostflowd serve --print-config > ghostflowd.toml; ghostflowd serve --config ghostflowd.toml\n"
      "  curl -s localhost:8787/v1/health\n"
      "  curl -s -X POST --data-binary @schema/examples/quick.json localhost:8787/v1/jobs\n"
      "  curl -s -H \"Authorization: Bearer $GHOSTFLOW_TOKEN\" localhost:8787/v1/jobs   # once tokens exist\n"
      "The API is described in docs/api.md, serving and access in docs/operations.md.");
}

}  // namespace ghostflow::server
