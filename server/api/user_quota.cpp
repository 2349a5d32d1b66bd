#include "api/user_quota.hpp"

#include "api/api_error.hpp"
#include "files/disk_space.hpp"
#include "store/storage_usage.hpp"

namespace ghostflow::server {

namespace {

// A client over its quota may try again after this many seconds: a constant, as for queue_full,
// since what frees a slot (one of the user's jobs ending, or being cancelled) has no estimate a
// client could rely on; tiny jobs end within it, and polling every 30 s costs the daemon nothing.
constexpr const char* quota_retry_after_s = "30";
// Space is freed by an operator, not by time: a minute between tries.
constexpr const char* disk_low_retry_after_s = "60";

}  // namespace

std::optional<ApiResponse> refuse_if_over_quota(ApiContext& ctx, const Caller& caller, long long adding) {
  if (!caller.has_quota()) return std::nullopt;
  const long long limit = ctx.limits.max_jobs_per_user;
  const long long mine = ctx.store.count_unfinished(*caller.user);
  if (mine + adding <= limit) return std::nullopt;
  auto r = api_error("quota_exceeded",
                     "user " + *caller.user + " has " + std::to_string(mine) + " jobs queued or running; " +
                         std::to_string(adding) + " more would pass the limit of " + std::to_string(limit) +
                         " per user (--max-jobs-per-user); retry once some have finished, or cancel some");
  r.headers.emplace_back("Retry-After", quota_retry_after_s);
  return r;
}

std::optional<ApiResponse> refuse_if_over_storage_quota(ApiContext& ctx, const Caller& caller, long long adding) {
  const long long quota = ctx.limits.max_stored_per_user;
  if (!caller.has_quota() || quota <= 0) return std::nullopt;
  const StorageUsage usage = storage_usage_of(ctx.store.db(), caller.user);
  if (usage.total() + adding <= quota) return std::nullopt;
  return api_error("storage_quota_exceeded",
                   "user " + *caller.user + " keeps " + describe_bytes(usage.total()) + " (results, series, snapshots, "
                   "checkpoints of " + std::to_string(usage.jobs) + " jobs); with about " + describe_bytes(adding) +
                   " more for this submission that would pass the quota of " + describe_bytes(quota) +
                   " per user (--max-stored-per-user); delete finished jobs to free room (ghostflow delete ID, "
                   "DELETE /v1/jobs/ID; GET /v1/users/me shows the usage)");
}

std::optional<ApiResponse> refuse_if_disk_low(ApiContext& ctx) {
  const long long floor = ctx.limits.min_free_disk;
  if (floor <= 0) return std::nullopt;
  const auto space = disk_space(ctx.snapshots_root.parent_path());
  if (!space || space->available_bytes >= floor) return std::nullopt;
  auto r = api_error("insufficient_storage",
                     "the daemon's disk has " + describe_bytes(space->available_bytes) + " free, below its floor of " +
                         describe_bytes(floor) + " (--min-free-disk): no job is accepted or started until its "
                         "operator frees space; retry later");
  r.headers.emplace_back("Retry-After", disk_low_retry_after_s);
  return r;
}

std::optional<ApiResponse> refuse_if_priority_too_high(const ApiContext& ctx, const Caller& caller, int priority) {
  const int ceiling = ctx.limits.max_priority_per_user;
  if (!caller.has_quota() || priority <= ceiling) return std::nullopt;
  // The shape of the other limits' refusals: a 422 with "errors" (job_admission.hpp).
  return spec_error_response(spec::SpecException(
      {{"/priority", "limit_exceeded",
        "priority " + std::to_string(priority) + " is above the highest a user may ask for on this daemon (" +
            std::to_string(ceiling) + ", --max-priority-per-user); an admin token may ask for more"}}));
}

}  // namespace ghostflow::server
