#include "plan/plan_endpoint.hpp"

#include "api/api_error.hpp"
#include "api/job_admission.hpp"
#include "admission/known_fft_plans.hpp"
#include "api/sweep_endpoints.hpp"
#include "plan/observation_store.hpp"
#include "plan/planner.hpp"
#include "sim/diagnostics/observables.hpp"
#include "spec/job_spec.hpp"

#include <algorithm>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

ApiResponse refuse(const std::string& code, const std::string& message, const std::string& path) {
  return spec_error_response(spec::SpecException({{path, code, message}}));
}

// The request's fields, or the 422 naming the one that is wrong.
std::variant<PlanRequest, ApiResponse> read_request(const json& body) {
  if (!body.is_object()) return refuse("wrong_type", "the body must be an object {job, tolerance, quantity}", "");
  for (const auto& [key, value] : body.items())
    if (key != "job" && key != "tolerance" && key != "quantity")
      return refuse("unknown_field", "unknown field '" + key + "': a plan takes job, tolerance and quantity", "/" + key);
  PlanRequest r;
  if (!body.contains("job")) return refuse("missing_field", "required field 'job' is missing", "/job");
  if (!body["job"].is_object()) return refuse("wrong_type", "must be an object (a job)", "/job");
  if (body["job"].contains("sweep"))
    return refuse("incompatible_fields", "a plan is for one job, not a sweep", "/job/sweep");
  r.job = body["job"];
  if (!body.contains("tolerance")) return refuse("missing_field", "required field 'tolerance' is missing", "/tolerance");
  if (!body["tolerance"].is_number()) return refuse("wrong_type", "must be a number", "/tolerance");
  r.tolerance = body["tolerance"].get<double>();
  if (!(r.tolerance > 0 && r.tolerance < 1))
    return refuse("out_of_range", "must be > 0 and < 1, a relative error (got " + spec::format_number(r.tolerance) + ")",
                  "/tolerance");
  if (body.contains("quantity")) {
    if (!body["quantity"].is_string()) return refuse("wrong_type", "must be a string", "/quantity");
    r.quantity = body["quantity"];
    const auto& keys = sim::final_value_keys();
    if (std::find(keys.begin(), keys.end(), r.quantity) == keys.end())
      return refuse("unknown_value", "'" + r.quantity + "' is not a final value (taylor_D, inclination_deg, ...)",
                    "/quantity");
  }
  return r;
}

json model_json(const ErrorModel& m, const SceneClass& cls) {
  const auto term = [](const FittedTerm& t, const char* fallback) {
    return json{{"constant", t.constant}, {"observations", t.observations},
                {"source", t.observations > 0 ? "data" : fallback}};
  };
  return {{"form", "rel_error = C_h h + C_n n^-2 + C_dt,p (dt/tau)^p"},
          {"grid", term(m.grid, "fallback: the neo-Hookean sphere's grid error, 7 % at h = a/8")},
          {"mesh", term(m.mesh, "fallback: Fig 6's oblate ghost, n = 36 -> 100 moves D by 0.03 %")},
          {"dt_first_order", term(m.dt1, "fallback: 1.8 % x dt/tau (the auto rule's calibration)")},
          {"dt_second_order", term(m.dt2, "fallback: 0.02 % x (dt/tau)^2 (the same runs)")},
          {"similar", {{"shape", cls.shape}, {"law", cls.law}, {"quantity", cls.quantity}, {"Ca", cls.Ca},
                       {"rule", "same shape, law and quantity, Ca within a factor 2"}}}};
}

}  // namespace

ApiResponse plan_job(ApiContext& ctx, const ApiCall& call) {
  auto body = parse_body(call.body);
  if (const auto* refusal = std::get_if<ApiResponse>(&body)) return *refusal;
  auto request = read_request(std::get<json>(body));
  if (const auto* refusal = std::get_if<ApiResponse>(&request)) return *refusal;
  const PlanRequest& r = std::get<PlanRequest>(request);

  // The job as given must be a valid job: its errors, not a plan's, are what the user must fix.
  auto as_given = admit_job_value(r.job, std::nullopt, ServerLimits{.max_grid = 512, .max_mesh_n = 160},
                                  ctx.threads_per_job, "", "/job");
  if (auto* refusal = std::get_if<ApiResponse>(&as_given)) return *refusal;
  const AdmittedJob& given = std::get<AdmittedJob>(as_given);
  const json& capsule = given.normalised.contains("capsule") ? given.normalised["capsule"] : given.normalised["capsules"][0];
  const auto& membrane = given.scene.capsule().membrane;
  const SceneClass cls{shape_class_of(capsule),
                       capsule.at("membrane").at("law").get<std::string>(),
                       membrane.G / sim::shear_modulus_in_law_units(membrane), r.quantity};

  refresh_error_observations(ctx.store.db());
  refresh_sweep_observations(ctx.store.db(), [&](long long sweep_id) { return finished_sweep_table(ctx, sweep_id); });
  const ErrorModel model = fit_error_model(similar_observations(ctx.store.db(), cls));
  const Plan plan = make_plan(r, model, ctx.limits, ctx.threads_per_job, ctx.cost, fft_plans_recorded_in(ctx.store.db()));

  json answer = {{"quantity", r.quantity}, {"tolerance", r.tolerance}, {"model", model_json(model, cls)},
                 {"considered", plan.considered}, {"refused", plan.refused},
                 {"under_resolved", plan.under_resolved}};
  if (plan.meeting.empty()) {
    std::string best = "no resolution was admitted";
    if (plan.most_accurate) {
      answer["best_achievable"] = to_json(*plan.most_accurate);
      best = "the best achievable is a predicted " + spec::format_number(plan.most_accurate->error.total()) +
             " (grid " + std::to_string(plan.most_accurate->grid) + ", mesh n " +
             std::to_string(plan.most_accurate->mesh_n) + ", " + plan.most_accurate->integrator + ", about " +
             spec::format_number(plan.most_accurate->run_time_s) + " s)";
    }
    answer["error"] = {{"code", "tolerance_unreachable"},
                       {"message", "no resolution within this daemon's limits (--max-grid " +
                                       std::to_string(ctx.limits.max_grid) + ", --max-mesh-n " +
                                       std::to_string(ctx.limits.max_mesh_n) + ", --max-steps, memory) is predicted to "
                                       "meet a relative error of " + spec::format_number(r.tolerance) + " in " +
                                       r.quantity + ": " + best},
                       {"path", "/tolerance"}};
    return json_response(422, answer);
  }
  answer["choice"] = to_json(plan.meeting.front());
  json runner_ups = json::array();
  for (std::size_t i = 1; i < plan.meeting.size(); ++i) runner_ups.push_back(to_json(plan.meeting[i]));
  answer["runner_ups"] = runner_ups;
  return json_response(200, answer);
}

}  // namespace ghostflow::server
