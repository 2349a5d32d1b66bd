#include "plan/planner.hpp"

#include "admission/cost_model.hpp"
#include "api/job_admission.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/run/companion_run.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/membrane/initial_mesh.hpp"
#include "sim/run/simulation.hpp"
#include "sim/time/time_step_choice.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <variant>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

// dt auto's step, then halves of it: for tolerances tighter than auto's accuracy rule.
constexpr int dt_halvings = 3;
constexpr double stability_fraction = 0.8;  // dt auto's own bound for the explicit steps

void set_resolution(json& job, int grid, int n, const std::string& integrator, const json& dt) {
  job["domain"]["grid"] = grid;
  job["numerics"]["integrator"] = integrator;
  job["time"]["dt"] = dt;
  if (job.contains("capsules") && job["capsules"].is_array())
    for (auto& c : job["capsules"]) c["mesh"]["n"] = n;
  else
    job["capsule"]["mesh"]["n"] = n;
}

sim::CompanionAxis companion_axis(ErrorAxis a) {
  switch (a) {
    case ErrorAxis::grid: return sim::CompanionAxis::grid;
    case ErrorAxis::mesh: return sim::CompanionAxis::mesh;
    case ErrorAxis::dt: return sim::CompanionAxis::dt;
  }
  return sim::CompanionAxis::grid;
}

// The candidate's job as admitted, or nothing when the spec layer or the limits refuse it.
std::optional<AdmittedJob> admit(const json& job, const ServerLimits& limits, int threads_per_job) {
  auto admitted = admit_job_value(job, std::nullopt, limits, threads_per_job);
  if (auto* ok = std::get_if<AdmittedJob>(&admitted)) return std::move(*ok);
  return std::nullopt;
}

bool explicitly_stable(const sim::Scene& sc) {
  if (sim::linearly_implicit(sc.numerics.integrator)) return true;
  return sc.time.dt <= stability_fraction * sim::rule_of_thumb_explicit_limit(sc) * (1 + 1e-9);
}

PlanCandidate candidate_of(const AdmittedJob& job, const ErrorModel& model, const CostConstants& cost,
                           const KnownFftPlans& known) {
  const sim::Scene& sc = job.scene;
  PlanCandidate c;
  c.grid = sc.domain.grid;
  c.mesh_n = sc.capsule().mesh.n;
  c.integrator = job.normalised.at("numerics").at("integrator").get<std::string>();
  c.dt = sc.time.dt;
  c.dt_auto = sc.time.dt_auto;
  c.error = predict_error(model, sc.domain.box / sc.domain.grid, c.mesh_n, sc.time.dt, sim::membrane_time_scale(sc),
                          sim::formal_order(sim::CompanionAxis::dt, sc.numerics.integrator));
  c.run_time_s = estimate_cost(sc, cost, known).run_time_s;
  c.job = job.spec;
  c.scene = sc;
  return c;
}

// What a companion along the candidate's dominant axis adds (priced only for the answers: a
// companion's sibling builds the mesh).
void price_companion(PlanCandidate& c, const CostConstants& cost, const KnownFftPlans& known) {
  sim::Scene with_companion = c.scene;
  with_companion.outputs.companion = companion_axis(c.error.dominant());
  if (const auto sibling = sim::companion_sibling(with_companion)) c.companion_s = estimate_cost(sibling->scene, cost, known).run_time_s;
}

constexpr std::size_t answers = 4;  // the choice and three runner-ups

}  // namespace

const std::vector<int>& planned_grids() {
  static const std::vector<int> g = {16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512};
  return g;
}
const std::vector<int>& planned_mesh_ns() {
  static const std::vector<int> n = {12, 18, 24, 36, 48, 64, 100};
  return n;
}
const std::vector<std::string>& planned_integrators() {
  static const std::vector<std::string> i = [] {
    std::vector<std::string> names;
    for (const auto& row : sim::integrator_table()) names.push_back(row.name);
    return names;
  }();
  return i;
}

Plan make_plan(const PlanRequest& request, const ErrorModel& model, const ServerLimits& limits, int threads_per_job,
               const CostConstants& cost, const KnownFftPlans& known) {
  Plan plan;
  json base = request.job;
  // The plan's own runs: no companion (the plan prices it separately), its own resolution.
  if (base.contains("outputs") && base["outputs"].is_object()) base["outputs"].erase("error_estimate");
  std::vector<PlanCandidate> all;
  // The rest mesh's longest edge for each n (the shape is the job's), built once.
  std::map<int, double> edge_max;
  const auto longest_edge = [&](const sim::Scene& sc) {
    const int n = sc.capsule().mesh.n;
    if (!edge_max.count(n)) edge_max[n] = sim::mesh_quality(sim::build_initial_mesh(sc)).edge_max;
    return edge_max[n];
  };
  for (const int grid : planned_grids()) {
    if (grid > limits.max_grid) continue;
    for (const int n : planned_mesh_ns()) {
      if (n > limits.max_mesh_n) continue;
      for (const auto& integrator : planned_integrators()) {
        json job = base;
        set_resolution(job, grid, n, integrator, "auto");
        ++plan.considered;
        const auto automatic = admit(job, limits, threads_per_job);
        if (!automatic) {
          ++plan.refused;
          continue;
        }
        // A mesh whose elements the grid cannot see from the start (edges longer than h: the
        // engine's under_resolved_membrane warning) has an error the model does not describe.
        if (longest_edge(automatic->scene) > automatic->scene.domain.box / grid) {
          ++plan.under_resolved;
          break;  // the same n on every integrator
        }
        all.push_back(candidate_of(*automatic, model, cost, known));
        double dt = automatic->scene.time.dt;
        for (int k = 0; k < dt_halvings; ++k) {
          dt /= 2;
          set_resolution(job, grid, n, integrator, dt);
          ++plan.considered;
          const auto fixed = admit(job, limits, threads_per_job);
          if (!fixed || !explicitly_stable(fixed->scene)) {
            ++plan.refused;
            break;  // smaller steps only take longer
          }
          all.push_back(candidate_of(*fixed, model, cost, known));
        }
      }
    }
  }
  std::sort(all.begin(), all.end(), [](const PlanCandidate& a, const PlanCandidate& b) {
    return a.run_time_s != b.run_time_s ? a.run_time_s < b.run_time_s : a.error.total() < b.error.total();
  });
  for (const auto& c : all)
    if (c.error.total() <= request.tolerance && plan.meeting.size() < answers) plan.meeting.push_back(c);
  for (auto& c : plan.meeting) price_companion(c, cost, known);
  if (plan.meeting.empty() && !all.empty()) {
    plan.most_accurate = *std::min_element(all.begin(), all.end(), [](const PlanCandidate& a, const PlanCandidate& b) {
      return a.error.total() != b.error.total() ? a.error.total() < b.error.total() : a.run_time_s < b.run_time_s;
    });
    price_companion(*plan.most_accurate, cost, known);
  }
  return plan;
}

json to_json(const PlanCandidate& c) {
  return {{"grid", c.grid},
          {"mesh_n", c.mesh_n},
          {"integrator", c.integrator},
          {"dt", c.dt},
          {"dt_setting", c.dt_auto ? json("auto") : json(c.dt)},
          {"predicted_error", c.error.total()},
          {"error_terms", {{"grid", c.error.grid}, {"mesh", c.error.mesh}, {"dt", c.error.dt}}},
          {"dominant_axis", to_string(c.error.dominant())},
          {"model", c.error.source},
          {"run_time_s", c.run_time_s},
          {"companion_s", c.companion_s},
          {"job", c.job}};
}

}  // namespace ghostflow::server
