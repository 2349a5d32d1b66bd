#include "api/user_quota.hpp"

#include "api/api_error.hpp"

namespace ghostflow::server {

namespace {

// A client over its quota may try again after this many seconds: a constant, as for queue_full,
// since what frees a slot (one of the user's jobs ending, or being cancelled) has no estimate a
// client could rely on; tiny jobs end within it, and polling every 30 s costs the daemon nothing.
constexpr const char* quota_retry_after_s = "30";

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
