#include "api/thread_context.hpp"

#include <memory>

namespace ghostflow::server {

ApiContext on_this_thread(const ApiContext& shared, const std::filesystem::path& db_file) {
  thread_local std::unique_ptr<JobStore> own;
  if (!own) own = std::make_unique<JobStore>(db_file);
  ApiContext ctx = {*own,          shared.pool, shared.limits, shared.workers, shared.threads_per_job,
                    shared.started_at, shared.cost, shared.snapshots_root, shared.auth};
  return ctx;
}

}  // namespace ghostflow::server
