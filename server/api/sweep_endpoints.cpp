#include "api/sweep_endpoints.hpp"

#include "api/access_control.hpp"
#include "api/api_error.hpp"
#include "admission/cost_model.hpp"
#include "api/job_admission.hpp"
#include "api/job_endpoints.hpp"
#include "api/job_json.hpp"
#include "admission/known_fft_plans.hpp"
#include "api/list_page.hpp"
#include "api/user_quota.hpp"
#include "log_text.hpp"
#include "spec/sweep.hpp"
#include "store/unix_time.hpp"
#include "wire/sweep_table.hpp"

#include <spdlog/spdlog.h>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

// In the order expand_sweep varies them (the keys of the "sweep" object, first slowest).
json axes_of(const json& sweep) {
  json axes = json::array();
  for (const auto& [path, values] : sweep.items()) axes.push_back({{"path", path}, {"values", values}});
  return axes;
}

json settings_json(const spec::SweepChild& c) {
  json s = json::object();
  for (const auto& [path, value] : c.settings) s[path] = value;
  return s;
}

json summary_json(const SweepRecord& sweep, const std::vector<std::pair<JobStatus, long long>>& by_status) {
  json counts = {{"queued", 0}, {"running", 0}, {"succeeded", 0}, {"failed", 0}, {"cancelled", 0}};
  long long total = 0, finished = 0, queued = 0;
  for (const auto& [status, n] : by_status) {
    counts[to_string(status)] = n;
    total += n;
    if (is_finished(status)) finished += n;
    if (status == JobStatus::queued) queued += n;
  }
  const char* status = finished == total ? "finished" : queued == total ? "queued" : "running";
  json axes = json::parse(sweep.axes, nullptr, false);
  json summary = {{"id", std::to_string(sweep.id)},
                  {"name", sweep.name},
                  {"created_at", iso8601(sweep.created_at)},
                  {"axes", axes.is_array() ? axes : json::array()},
                  {"jobs_total", total},
                  {"counts", counts},
                  {"status", status}};
  if (sweep.owner) summary["owner"] = *sweep.owner;
  return summary;
}

json table_of(ApiContext& ctx, const SweepRecord& sweep, const std::vector<JobRecord>& jobs) {
  std::vector<wire::SweepChildOutcome> children;
  const double now = unix_now();
  for (const auto& j : jobs) {
    wire::SweepChildOutcome c{std::to_string(j.id), to_string(j.status),
                              j.sweep_settings ? json::parse(*j.sweep_settings, nullptr, false) : json::object(),
                              nullptr, {}};
    if (j.started_at) c.wall_s = j.finished_at.value_or(now) - *j.started_at;
    // The child's summary, not its result: a table of 256 children never parses their series.
    if (is_finished(j.status))
      if (const auto r = ctx.store.summary(j.id); r && !r->empty()) c.result = json::parse(*r, nullptr, false);
    children.push_back(std::move(c));
  }
  json axes = json::parse(sweep.axes, nullptr, false);
  if (!axes.is_array()) axes = json::array();
  return wire::sweep_table_json(std::to_string(sweep.id), sweep.name, axes, children);
}

}  // namespace

ApiResponse unknown_sweep(long long id) {
  return api_error("unknown_sweep",
                   "there is no sweep " + std::to_string(id) + " (GET /v1/sweeps lists them)");
}

ApiResponse submit_sweep(ApiContext& ctx, json body, std::optional<long long> query_priority, bool dry_run,
                         const Caller& caller) {
  // The priority is the queue's, not the spec's: out of the body before the children are
  // parsed, then given to every child (the query's wins, as for a single job).
  std::vector<spec::SpecError> priority_errors;
  const auto body_priority = take_priority(body, priority_errors);
  if (!priority_errors.empty()) return spec_error_response(spec::SpecException(std::move(priority_errors)));
  if (!query_priority && body_priority) query_priority = *body_priority;
  // Nor may a sweep vary it (the sweep's plan refuses that): one priority for the whole sweep,
  // checked against the caller's ceiling below.
  std::optional<spec::SweepPlan> plan;
  try {
    plan.emplace(body);
  } catch (const spec::SpecException& e) {
    return spec_error_response(e);
  }
  struct Admitted {
    AdmittedJob job;
    json settings;
  };
  // One child at a time, each validated and admitted before the next is built; the first one
  // refused refuses the sweep.
  std::vector<Admitted> admitted;
  admitted.reserve(plan->size());
  for (std::size_t k = 0; k < plan->size(); ++k) {
    spec::SweepChild c = plan->child(k);
    auto a = admit_job_value(std::move(c.job), query_priority, ctx.limits, ctx.threads_per_job,
                             "with " + spec::describe_settings(c) + ": ");
    if (auto* refusal = std::get_if<ApiResponse>(&a)) return *refusal;
    admitted.push_back({std::move(std::get<AdmittedJob>(a)), settings_json(c)});
  }
  // Every child has the same priority; each is checked all the same.
  for (const auto& a : admitted)
    if (auto refusal = refuse_if_priority_too_high(ctx, caller, a.job.priority)) return *refusal;
  const json axes = axes_of(body.at("sweep"));
  const std::string name =
      body.contains("name") && body["name"].is_string() ? body["name"].get<std::string>() : "sweep";

  if (dry_run) {
    json out = json::array();
    double total = 0;
    const KnownFftPlans known = fft_plans_recorded_in(ctx.store.db());
    for (const auto& a : admitted) {
      const CostEstimate e = estimate_cost(a.job.scene, ctx.cost, known);
      total += e.run_time_s;
      out.push_back({{"settings", a.settings}, {"spec", a.job.normalised}, {"estimate", to_json(e)}});
    }
    return json_response(200, {{"dry_run", true},
                               {"axes", axes},
                               {"children", out},
                               {"estimate", {{"wall_s", total}, {"children", admitted.size()}}}});
  }

  if (auto refusal = refuse_if_disk_low(ctx)) return *refusal;
  if (auto refusal = refuse_if_queue_full(ctx, (long long)admitted.size())) return *refusal;
  if (auto refusal = refuse_if_over_quota(ctx, caller, (long long)admitted.size())) return *refusal;
  long long stored = 0;
  for (const auto& a : admitted) stored += estimate_cost(a.job.scene).stored_bytes;
  if (auto refusal = refuse_if_over_storage_quota(ctx, caller, stored)) return *refusal;
  std::vector<NewChild> rows;
  for (const auto& a : admitted)
    rows.push_back({{a.job.scene.name, a.job.priority, a.job.spec.dump(), a.job.normalised.dump()}, a.settings.dump()});
  // Committed before the 201: the sweep and every child, or (on failure) none of them.
  const SubmittedSweep s = jobs_of(ctx).submit_sweep({name, body.dump(), axes.dump()}, rows, caller.user);
  spdlog::info("sweep.submitted id={} name={} children={} owner={}", s.id, log_quoted(name), s.job_ids.size(),
               log_quoted(caller.user.value_or("")));
  json ids = json::array();
  for (const long long id : s.job_ids) ids.push_back(std::to_string(id));
  auto r = json_response(201, {{"sweep_id", std::to_string(s.id)}, {"jobs", ids}, {"status", "queued"}});
  r.headers.emplace_back("Location", "/v1/sweeps/" + std::to_string(s.id));
  return r;
}

ApiResponse list_sweeps(ApiContext& ctx, const ApiCall& call) {
  const auto paging = list_page(call.target);
  if (const auto* refusal = std::get_if<ApiResponse>(&paging)) return *refusal;
  const auto [lim, off] = std::get<ListPage>(paging);
  const auto owner = list_owner_filter(call);
  if (const auto* refusal = std::get_if<ApiResponse>(&owner)) return *refusal;
  const auto page = ctx.store.list_sweeps(lim, off, std::get<OwnerFilter>(owner));
  json sweeps = json::array();
  for (const auto& s : page.sweeps) sweeps.push_back(summary_json(s, ctx.store.sweep_counts(s.id)));
  return json_response(200, {{"sweeps", sweeps}, {"total", page.total}, {"limit", lim}, {"offset", off}});
}

ApiResponse get_sweep(ApiContext& ctx, const ApiCall& call) {
  const auto sweep = ctx.store.find_sweep(call.id);
  if (!sweep) return unknown_sweep(call.id);
  const auto jobs = ctx.store.sweep_jobs(call.id);
  json body = summary_json(*sweep, ctx.store.sweep_counts(call.id));
  json children = json::array();
  const double now = unix_now();
  for (const auto& j : jobs) children.push_back(job_json(j, now));
  body["jobs"] = children;
  return json_response(200, body);
}

ApiResponse sweep_table(ApiContext& ctx, const ApiCall& call) {
  const auto sweep = ctx.store.find_sweep(call.id);
  if (!sweep) return unknown_sweep(call.id);
  if (const auto kept = ctx.store.finished_table(call.id)) return {200, "application/json", *kept, {}};
  if (const auto table = finished_sweep_table(ctx, call.id)) return json_response(200, *table);
  return json_response(200, table_of(ctx, *sweep, ctx.store.sweep_jobs(call.id)));
}

ApiResponse cancel_sweep(ApiContext& ctx, const ApiCall& call) {
  const auto sweep = ctx.store.find_sweep(call.id);
  if (!sweep) return unknown_sweep(call.id);
  long long cancelled = 0, requested = 0;
  // Queued children first: stopping a running one frees its worker, which would otherwise claim
  // the next queued child of this very sweep before the loop reached it.
  const auto jobs = ctx.store.sweep_jobs(call.id);
  for (const bool queued_pass : {true, false})
    for (const auto& j : jobs) {
      if (is_finished(j.status) || (j.status == JobStatus::queued) != queued_pass) continue;
      switch (jobs_of(ctx).cancel(j)) {
        case CancelOutcome::cancelled: ++cancelled; break;
        case CancelOutcome::requested: ++requested; break;
        case CancelOutcome::already_requested:  // asked by an earlier call: not this one's
        case CancelOutcome::already_finished: break;
      }
    }
  spdlog::info("sweep.cancel id={} cancelled={} cancel_requested={}", call.id, cancelled, requested);
  return json_response(200, {{"id", std::to_string(call.id)}, {"cancelled", cancelled}, {"cancel_requested", requested}});
}

std::optional<json> finished_sweep_table(ApiContext& ctx, long long sweep_id) {
  if (const auto kept = ctx.store.finished_table(sweep_id)) return json::parse(*kept);
  const auto sweep = ctx.store.find_sweep(sweep_id);
  if (!sweep) return std::nullopt;
  const auto jobs = ctx.store.sweep_jobs(sweep_id);
  for (const auto& j : jobs)
    if (!is_finished(j.status)) return std::nullopt;
  json table = table_of(ctx, *sweep, jobs);
  // Its children will not change: the table is made once (every child's result asks for it).
  ctx.store.keep_finished_table(sweep_id, (long long)jobs.size(), table.dump());
  return table;
}

}  // namespace ghostflow::server
