#pragma once
// What the API handlers share: a store connection of the calling thread's own, the worker pool (to wake it
// and to cancel running jobs) and the daemon's settings.
#include "admission/cost_calibration.hpp"
#include "api/request_target.hpp"
#include "admission/server_limits.hpp"
#include "auth/access_policy.hpp"
#include "auth/caller.hpp"
#include "jobs/worker_pool.hpp"
#include "store/job_store.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace ghostflow::server {

struct ApiContext {
  JobStore& store;
  WorkerPool& pool;
  ServerLimits limits;
  int workers = 1;
  int threads_per_job = 1;
  double started_at = 0;  // Unix seconds
  CostConstants cost;     // this machine's step-cost constants (dry-run estimates)
  std::filesystem::path snapshots_root;  // <data>/snapshots: a deleted job's files go with it
  AuthMode auth = AuthMode::tokens_if_any;  // when a request needs a token (auth/access_policy.hpp)
};

// One routed request: its target, the job id when the path names one, the body, and who sent it
// (the router has already checked that they may see the job or sweep `id` names).
struct ApiCall {
  const RequestTarget& target;
  long long id = 0;
  const std::string& body;
  Caller caller = Caller::anonymous();
};

}  // namespace ghostflow::server
