#pragma once
// /v1/jobs: submit (and dry run), list, status, cancel, events.
#include "api/api_context.hpp"
#include "jobs/job_service.hpp"

#include <optional>

namespace ghostflow::server {

ApiResponse submit_job(ApiContext& ctx, const ApiCall& call);   // POST /v1/jobs
ApiResponse list_jobs(ApiContext& ctx, const ApiCall& call);    // GET  /v1/jobs
ApiResponse get_job(ApiContext& ctx, const ApiCall& call);      // GET  /v1/jobs/{id}
ApiResponse cancel_job(ApiContext& ctx, const ApiCall& call);   // POST /v1/jobs/{id}/cancel
ApiResponse job_events(ApiContext& ctx, const ApiCall& call);   // GET  /v1/jobs/{id}/events

// The job service (jobs/job_service.hpp) over this thread's store and the pool.
inline JobService jobs_of(ApiContext& ctx) { return JobService(ctx.store, ctx.pool, ctx.snapshots_root); }

// 503 queue_full (with Retry-After) when `adding` more jobs would pass this server's queue limit.
std::optional<ApiResponse> refuse_if_queue_full(ApiContext& ctx, long long adding);

// 404 for a job id that does not exist (or that the caller may not see).
ApiResponse unknown_job(long long id);

}  // namespace ghostflow::server
