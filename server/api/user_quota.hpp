#pragma once
// Per-user quotas of token users that are not admins (ServerLimits: --max-jobs-per-user,
// --max-priority-per-user). The anonymous user of a daemon without tokens and admins are bound by
// the daemon's own limits only (--max-queue).
#include "api/api_context.hpp"

#include <optional>

namespace ghostflow::server {

// 429 quota_exceeded, with Retry-After, when `adding` more jobs (a sweep: its children) would give
// the caller more than --max-jobs-per-user jobs queued and running.
std::optional<ApiResponse> refuse_if_over_quota(ApiContext& ctx, const Caller& caller, long long adding);

// 507 storage_quota_exceeded when what the caller keeps (store rows, snapshots, checkpoints:
// store/storage_usage.hpp) and what `adding` more bytes (the new jobs' estimates) would keep pass
// --max-stored-per-user.
std::optional<ApiResponse> refuse_if_over_storage_quota(ApiContext& ctx, const Caller& caller, long long adding);

// 503 insufficient_storage, with Retry-After, while the data directory's disk has less free
// space than --min-free-disk: nothing new is accepted that could not be stored.
std::optional<ApiResponse> refuse_if_disk_low(ApiContext& ctx);

// 422 limit_exceeded at /priority when the caller asks for a priority above their ceiling. A
// ceiling does not pass with time, so this is not a 429: the job must ask for less.
std::optional<ApiResponse> refuse_if_priority_too_high(const ApiContext& ctx, const Caller& caller, int priority);

}  // namespace ghostflow::server
