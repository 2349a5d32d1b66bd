#include "api/service_endpoints.hpp"

#include "api/api_error.hpp"
#include "api/job_admission.hpp"
#include "auth/access_policy.hpp"
#include "sim/diagnostics/observables.hpp"
#include "sim/diagnostics/orientation_tracker.hpp"
#include "spec/field_reader.hpp"
#include "spec/job_schema.hpp"
#include "store/migrations.hpp"
#include "store/storage_usage.hpp"
#include "store/unix_time.hpp"

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

json limits_json(const ServerLimits& l) {
  return {{"max_body_bytes", l.max_body_bytes}, {"max_grid", l.max_grid}, {"max_mesh_n", l.max_mesh_n},
          {"max_steps", l.max_steps}, {"max_queue", l.max_queue},
          {"max_job_memory_bytes", l.max_job_memory}, {"memory_budget_bytes", l.memory_budget},
          {"max_jobs_per_user", l.max_jobs_per_user}, {"max_priority_per_user", l.max_priority_per_user},
          {"max_stored_per_user_bytes", l.max_stored_per_user}, {"min_free_disk_bytes", l.min_free_disk},
          {"max_running_per_user", l.max_running_per_user}, {"max_job_wall_s", l.max_job_wall_s}};
}

}  // namespace

namespace {

bool token_required_now(ApiContext& ctx) {
  TokenStore tokens(ctx.store.db());
  return token_required(tokens, ctx.auth);
}

}  // namespace

ApiResponse health(ApiContext& ctx, const ApiCall&) {
  const bool required = token_required_now(ctx);
  return json_response(200, {{"status", "ok"},
                             // Health answers without a token; this says whether the rest does
                             // ("off": anyone who reaches the daemon may use all of it).
                             {"auth", required ? "on" : "off"},
                             {"auth_mode", to_string(ctx.auth)},
                             {"token_required", required},
                             {"version", GHOSTFLOW_VERSION},
                             {"schema_version", latest_schema_version()},
                             {"workers", ctx.workers},
                             {"threads_per_job", ctx.threads_per_job},
                             {"running", ctx.pool.running()},
                             {"reserved_memory_bytes", ctx.pool.reserved_memory()},
                             {"queued", ctx.store.count(JobStatus::queued)},
                             {"uptime_s", unix_now() - ctx.started_at},
                             {"limits", limits_json(ctx.limits)}});
}

ApiResponse user_me(ApiContext& ctx, const ApiCall& call) {
  const Caller& who = call.caller;
  const StorageUsage usage = storage_usage_of(ctx.store.db(), who.user);
  json body = {{"user", who.user ? json(*who.user) : json(nullptr)},
               {"admin", who.admin},
               {"auth", token_required_now(ctx) ? "on" : "off"},
               {"usage", {{"queued", ctx.store.count_of(who.user, JobStatus::queued)},
                          {"running", ctx.store.count_of(who.user, JobStatus::running)},
                          {"jobs", usage.jobs},
                          {"stored_bytes", usage.stored_bytes},
                          {"snapshot_bytes", usage.snapshot_bytes},
                          {"total_bytes", usage.total()}}}};
  // The per-user quotas bind token users that are not admins; the rest have only the daemon's
  // own limits (health's "limits"). Fair share holds for everyone.
  if (who.has_quota())
    body["quotas"] = {{"max_jobs", ctx.limits.max_jobs_per_user},
                      {"max_stored_bytes", ctx.limits.max_stored_per_user},
                      {"max_priority", ctx.limits.max_priority_per_user}};
  else
    body["quotas"] = nullptr;
  body["fair_share"] = {{"max_running", ctx.limits.max_running_per_user}, {"max_job_wall_s", ctx.limits.max_job_wall_s}};
  return json_response(200, body);
}

namespace {

// The observable table (sim/diagnostics/observables.hpp) for clients: what each series name
// records, and which final value each column ends as.
json observables_json() {
  json out = json::array();
  for (const auto& o : sim::observables()) {
    json finals = json::array();
    for (const auto& f : o.finals) finals.push_back({{"column", f.column}, {"key", f.key}, {"offset", f.offset}});
    out.push_back({{"name", o.name}, {"columns", o.columns}, {"unit", o.unit}, {"help", o.help}, {"finals", finals}});
  }
  return out;
}

json motion_regimes_json() {
  json out = json::array();
  for (const auto& r : sim::motion_regimes()) out.push_back({{"name", r.name}, {"meaning", r.meaning}});
  return out;
}

json final_values_json() {
  json out = json::array();
  for (const auto& v : sim::final_values()) out.push_back({{"key", v.key}, {"help", v.help}});
  return out;
}

}  // namespace

ApiResponse job_schema(ApiContext& ctx, const ApiCall&) {
  json fields = json::array();
  for (const auto& f : spec::documented_fields()) fields.push_back(spec::to_json(f));
  json body = {{"fields", fields},
               {"limits", limits_json(ctx.limits)},
               {"observables", observables_json()},
               {"final_values", final_values_json()},
               {"motion_regimes", motion_regimes_json()}};
  body["json_schema"] = json::parse(spec::job_schema().dump());
  return json_response(200, body);
}

}  // namespace ghostflow::server
