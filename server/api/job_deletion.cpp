#include "api/job_deletion.hpp"

#include "api/api_error.hpp"
#include "api/job_endpoints.hpp"

namespace ghostflow::server {

// Only the job's owner or an admin gets here: the router answers anyone else 404, as for a job
// that does not exist (api/access_control.hpp).
ApiResponse delete_job(ApiContext& ctx, const ApiCall& call) {
  const auto job = ctx.store.find(call.id);
  if (!job) return unknown_job(call.id);
  const std::string id = std::to_string(call.id);
  // A job left running by a store failure, which nothing runs any more, may go too.
  switch (jobs_of(ctx).remove(*job)) {
    case JobStore::RemoveOutcome::removed: return json_response(200, {{"id", id}, {"deleted", true}});
    case JobStore::RemoveOutcome::absent: return unknown_job(call.id);  // deleted by another request meanwhile
    case JobStore::RemoveOutcome::running: break;
  }
  // Deleting under a running worker would fail its writes half-way; cancelling first is the
  // client's call, so that a delete never stops a run by surprise.
  return api_error("wrong_state", "job " + id + " is running; cancel it first (POST /v1/jobs/" + id +
                                      "/cancel) and delete it once its status is cancelled");
}

}  // namespace ghostflow::server
