#include "accuracy_json.hpp"

#include <cmath>

namespace ghostflow::wire {

namespace {

using json = nlohmann::json;

// A run "ends at" a published time when its last sample is within half a step of it.
bool ends_at(const sim::RunSummary& s, double t) { return std::abs(s.final_t - t) < 1e-6 + 1e-9 * t; }

void add_linear_theory(json& comparisons, const sim::RunSummary& s, const sim::MemorySink& sink) {
  const auto& lt = *s.linear_theory;
  if (lt.t.empty() || sink.samples.empty()) return;
  const auto d = sink.samples.back().values.find("taylor_D");
  if (d == sink.samples.back().values.end()) return;
  comparisons.push_back(comparison_json("linear_theory", "taylor_D", lt.t.back(), d->second, lt.taylor_D.back(),
                                        "Barthes-Biesel & Rallison (1981), eqs 17-21"));
}

// The paper's values for this scene that this run can be compared with; returns how many steady
// values were left out because this run has no steady state to compare: it ended before the
// paper's runs settled, or the capsule tumbled.
int add_paper(json& comparisons, json& errors, const sim::RunSummary& s, const sim::MemorySink& sink,
              const FinalValues& f) {
  int not_steady = 0;
  for (const auto& pv : s.paper) {
    std::optional<double> ours;
    double t = pv.t < 0 ? f.t : pv.t;
    if (pv.quantity == "linear_theory_error") {
      if (s.linear_theory && (pv.t < 0 || ends_at(s, pv.t))) ours = s.linear_theory->taylor_D_final_rel;
      t = s.final_t;
    } else if (pv.t >= 0) {
      ours = series_value_at(sink, pv.quantity, pv.t);
    } else if (s.final_t + 1e-9 < pv.steady_after || s.tumbled()) {
      ++not_steady;
    } else if (const auto it = f.values.find(pv.quantity); it != f.values.end()) {
      ours = it->second;
    }
    if (!ours) continue;
    json c = comparison_json("paper", pv.quantity, t, *ours, pv.value, pv.source);
    if (c.contains("rel_error") && pv.quantity != "linear_theory_error")
      errors[pv.quantity + "_rel"] = c["rel_error"];
    comparisons.push_back(std::move(c));
  }
  return not_steady;
}

}  // namespace

json comparison_json(const std::string& reference, const std::string& quantity, double t, double ours, double value,
                     const std::string& source) {
  json c = {{"reference", reference}, {"quantity", quantity}, {"source", source}};
  if (std::isfinite(t)) c["t"] = t;
  if (std::isfinite(ours)) c["ours"] = ours;
  if (std::isfinite(value)) c["value"] = value;
  if (std::isfinite(ours) && std::isfinite(value)) {
    c["difference"] = ours - value;
    if (std::abs(value) > 1e-12) c["rel_error"] = std::abs(ours - value) / std::abs(value);
  }
  return c;
}

json accuracy_json(const sim::RunSummary& summary, const sim::MemorySink& sink, const FinalValues& final) {
  json a = {{"steps", summary.steps}};
  if (std::isfinite(summary.wall_s)) a["wall_s"] = summary.wall_s;
  json comparisons = json::array();
  json paper_errors = json::object();
  if (summary.linear_theory) add_linear_theory(comparisons, summary, sink);
  const int not_steady = add_paper(comparisons, paper_errors, summary, sink, final);

  if (summary.linear_theory) {
    a["reference"] = "linear_theory";
    json errors = json::object();
    const auto& lt = *summary.linear_theory;
    if (std::isfinite(lt.taylor_D_final_rel)) errors["taylor_D_final_rel"] = lt.taylor_D_final_rel;
    if (std::isfinite(lt.taylor_D_max_rel)) errors["taylor_D_max_rel"] = lt.taylor_D_max_rel;
    a["errors"] = errors;
    a["note"] = "linear theory is valid for G*beta << 1; on a 4a box the grid (+) and periodic-image (-) "
                "errors partly cancel near 32^3";
  } else if (!paper_errors.empty()) {
    a["reference"] = "paper";
    a["errors"] = paper_errors;
    a["note"] = std::string("against the numbers the paper publishes for this scene, themselves discretised "
                            "results (its refinement studies spread by several %): a difference within that "
                            "spread is agreement. ") + sim::paper_reference_caveats;
  } else {
    a["reference"] = "none";
    a["note"] = "no reference for this scene: submit it as a refinement sweep (e.g. \"sweep\": {\"domain.grid\": "
                "[32, 64, 128]}) for a Richardson estimate";
  }
  if (not_steady > 0) {
    a["note"] = a["note"].get<std::string>() + " (" + std::to_string(not_steady) +
                " published steady value(s) not compared: " +
                (summary.tumbled() ? "the capsule tumbled, so it has no steady shape; the paper reports one"
                         : "this run ends before the paper's steady state") + ")";
  }
  if (!comparisons.empty()) a["comparisons"] = comparisons;
  return a;
}

}  // namespace ghostflow::wire
