#pragma once
// What this daemon accepts, beyond what the spec layer calls valid: the operator's limits on the
// size of one job and of the queue (`ghostflowd serve --max-grid ...`). A refusal names the
// limit, the option that sets it and the value given.
#include "sim/scene.hpp"
#include "spec/job_spec.hpp"
#include "spec/spec_error.hpp"

#include <cstddef>
#include <vector>

namespace ghostflow::server {

struct ServerLimits {
  std::size_t max_body_bytes = 1 << 20;  // larger requests: 413
  int max_grid = 256;                    // domain.grid
  int max_mesh_n = 100;                  // capsule.mesh.n
  double max_steps = spec::max_steps;    // time.end / time.dt (the spec layer's own bound by default)
  long long max_queue = 1000;            // queued jobs; more: 503 queue_full
  // Memory (fluid + mesh + outputs, from the cost model's estimate), in bytes. 0 for the budget:
  // three quarters of this machine's memory, found at start-up. A job over either is refused; the
  // workers start a queued job only when its estimate fits in what the running ones leave.
  long long max_job_memory = 0;          // 0: the budget
  long long memory_budget = 0;           // across all running jobs
  // Per user, for token users that are not admins (the anonymous user of a daemon without tokens
  // and admins have only the limits above): queued + running jobs, a sweep's children each
  // counted (more: 429 quota_exceeded); and the highest priority they may ask for (more: 422).
  long long max_jobs_per_user = 256;     // one sweep of the largest size
  int max_priority_per_user = 0;         // they may order their own jobs down, not jump the queue
  // Disk. What one such user may keep (store rows, snapshots, checkpoints; more: 507
  // storage_quota_exceeded; 0 at start-up: a quarter of the data directory's disk), and the free
  // space below which no job starts and submissions get 503 insufficient_storage.
  long long max_stored_per_user = 0;
  long long min_free_disk = 1LL << 30;
  // Fair share (the worker pool's, said here for /v1/users/me and health): workers one user may
  // hold while another waits (0 until start-up: half the workers) and the longest run of a job
  // (seconds; 0: no limit).
  int max_running_per_user = 0;
  double max_job_wall_s = 0;
};

// Fills in the memory limits left at 0 from the machine's physical memory.
void resolve_memory_defaults(ServerLimits& limits);

// Errors (with JSON paths, for a 422) of a scene that the spec layer accepted.
std::vector<spec::SpecError> check_limits(const sim::Scene& scene, const ServerLimits& limits);

}  // namespace ghostflow::server
