#include "api/job_endpoints.hpp"

#include "api/access_control.hpp"
#include "api/api_error.hpp"
#include "admission/cost_model.hpp"
#include "api/job_admission.hpp"
#include "api/job_json.hpp"
#include "admission/known_fft_plans.hpp"
#include "api/list_page.hpp"
#include "api/sweep_endpoints.hpp"
#include "api/user_quota.hpp"
#include "log_text.hpp"
#include "sim/run/run_warnings.hpp"
#include "store/unix_time.hpp"
#include "wire/result_json.hpp"
#include "wire/time_step_json.hpp"

#include <spdlog/spdlog.h>

#include <optional>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

// A client that gets 503 queue_full may try again after this many seconds.
constexpr const char* queue_full_retry_after_s = "30";

// The time step is the prediction the job was admitted on: for "dt": "auto" the run recomputes
// its explicit limit by power iteration (runtime.time_step in the result).
// With what the scene alone says before it runs (sim/run_warnings.hpp): the run's result would
// carry the same warnings.
ApiResponse dry_run(const AdmittedJob& job, const CostConstants& cost, const KnownFftPlans& known) {
  return json_response(200, {{"dry_run", true},
                             {"spec", job.normalised},
                             {"priority", job.priority},
                             {"time_step", wire::time_step_json(sim::predict_time_step(job.scene))},
                             {"estimate", to_json(estimate_cost(job.scene, cost, known))},
                             {"warnings", wire::warnings_json(sim::scene_warnings(job.scene))}});
}

}  // namespace

std::optional<ApiResponse> refuse_if_queue_full(ApiContext& ctx, long long adding) {
  const long long queued = ctx.store.count(JobStatus::queued);
  if (queued + adding <= ctx.limits.max_queue) return std::nullopt;
  auto r = api_error("queue_full",
                     "the queue holds " + std::to_string(queued) + " jobs; " + std::to_string(adding) +
                         " more would pass this server's limit (--max-queue " + std::to_string(ctx.limits.max_queue) +
                         "); retry later" + (adding > 1 ? " or submit a smaller sweep" : ""));
  r.headers.emplace_back("Retry-After", queue_full_retry_after_s);
  return r;
}

ApiResponse unknown_job(long long id) {
  return api_error("unknown_job", "there is no job " + std::to_string(id) + " (GET /v1/jobs lists them)");
}

ApiResponse submit_job(ApiContext& ctx, const ApiCall& call) {
  const auto priority = integer_param(call.target, "priority", min_priority, max_priority);
  if (const auto* refusal = std::get_if<ApiResponse>(&priority)) return *refusal;
  const auto is_dry_run = bool_param(call.target, "dry_run");
  if (const auto* refusal = std::get_if<ApiResponse>(&is_dry_run)) return *refusal;

  auto body = parse_body(call.body);
  if (auto* refusal = std::get_if<ApiResponse>(&body)) return *refusal;
  json& spec = std::get<json>(body);
  if (spec.is_object() && spec.contains("sweep"))
    return submit_sweep(ctx, std::move(spec), std::get<0>(priority), std::get<0>(is_dry_run).value_or(false),
                        call.caller);

  auto admitted = admit_job_value(std::move(spec), std::get<0>(priority), ctx.limits, ctx.threads_per_job);
  if (const auto* refusal = std::get_if<ApiResponse>(&admitted)) return *refusal;
  const auto& job = std::get<AdmittedJob>(admitted);
  if (auto refusal = refuse_if_priority_too_high(ctx, call.caller, job.priority)) return *refusal;
  if (std::get<0>(is_dry_run).value_or(false)) return dry_run(job, ctx.cost, fft_plans_recorded_in(ctx.store.db()));

  if (auto refusal = refuse_if_disk_low(ctx)) return *refusal;
  if (auto refusal = refuse_if_queue_full(ctx, 1)) return *refusal;
  if (auto refusal = refuse_if_over_quota(ctx, call.caller, 1)) return *refusal;
  if (auto refusal = refuse_if_over_storage_quota(ctx, call.caller, estimate_cost(job.scene).stored_bytes))
    return *refusal;

  // Committed before the 201 goes out: an accepted job survives any crash after this line.
  const long long id =
      jobs_of(ctx).submit({job.scene.name, job.priority, job.spec.dump(), job.normalised.dump()}, call.caller.user);
  spdlog::info("job.submitted id={} name={} priority={} owner={}", id, log_quoted(job.scene.name), job.priority,
               log_quoted(call.caller.user.value_or("")));
  auto r = json_response(201, {{"id", std::to_string(id)}, {"status", "queued"}});
  r.headers.emplace_back("Location", "/v1/jobs/" + std::to_string(id));
  return r;
}

ApiResponse list_jobs(ApiContext& ctx, const ApiCall& call) {
  std::vector<JobStatus> statuses;
  if (const auto names = list_param(call.target, "status")) {
    for (const auto& name : *names) {
      const auto s = job_status_from(name);
      if (!s) return invalid_parameter("status", "unknown status '" + name + "'; one of queued, running, succeeded, failed, cancelled (comma-separated for several)");
      statuses.push_back(*s);
    }
  }
  const auto paging = list_page(call.target);
  if (const auto* refusal = std::get_if<ApiResponse>(&paging)) return *refusal;
  const auto [lim, off] = std::get<ListPage>(paging);
  const auto owner = list_owner_filter(call);
  if (const auto* refusal = std::get_if<ApiResponse>(&owner)) return *refusal;
  const auto page = ctx.store.list(statuses, lim, off, std::get<OwnerFilter>(owner));
  const double now = unix_now();
  json jobs = json::array();
  for (const auto& j : page.jobs) jobs.push_back(job_json(j, now));
  return json_response(200, {{"jobs", jobs}, {"total", page.total}, {"limit", lim}, {"offset", off}});
}

ApiResponse get_job(ApiContext& ctx, const ApiCall& call) {
  const auto job = ctx.store.find(call.id);
  if (!job) return unknown_job(call.id);
  json body = job_json(*job, unix_now());
  // Where a crash or a restart would resume it from (its state stays in the store).
  if (const auto c = ctx.store.checkpoint(call.id, false))
    body["checkpoint"] = {{"step", c->step}, {"t", c->t}, {"written_at", iso8601(c->written_at)}};
  return json_response(200, body);
}

ApiResponse cancel_job(ApiContext& ctx, const ApiCall& call) {
  const long long id = call.id;
  const auto job = ctx.store.find(id);
  if (!job) return unknown_job(id);
  switch (jobs_of(ctx).cancel(*job)) {
    case CancelOutcome::requested:
    case CancelOutcome::already_requested: {
      auto now = ctx.store.find(id);
      json body = now ? job_json(*now, unix_now()) : json{{"id", std::to_string(id)}};
      body["cancel_requested"] = true;
      return json_response(202, body);
    }
    case CancelOutcome::cancelled: return json_response(200, job_json(*ctx.store.find(id), unix_now()));
    case CancelOutcome::already_finished: break;
  }
  const auto now = ctx.store.find(id);
  const std::string status = now ? to_string(now->status) : "finished";
  return api_error("wrong_state",
                   "job " + std::to_string(id) + " has status " + status + "; only queued or running jobs can be cancelled");
}

ApiResponse job_events(ApiContext& ctx, const ApiCall& call) {
  if (!ctx.store.find(call.id)) return unknown_job(call.id);
  json events = json::array();
  for (const auto& e : ctx.store.events(call.id))
    events.push_back({{"at", iso8601(e.at)}, {"event", e.event}, {"detail", e.detail}});
  return json_response(200, {{"id", std::to_string(call.id)}, {"events", events}});
}

}  // namespace ghostflow::server
