#include "companion_json.hpp"

#include "sim/run/companion_run.hpp"

#include <cmath>
#include <optional>

namespace ghostflow::wire {

namespace {

using json = nlohmann::json;

json estimates_json(const sim::CompanionRun& c, const FinalValues& ours, const FinalValues& theirs) {
  json out = json::object();
  const double factor = c.sibling.error_factor();
  for (const auto& [key, q] : ours.values) {
    const auto other = theirs.values.find(key);
    if (other == theirs.values.end()) continue;
    const double error = factor * std::abs(q - other->second);
    json e = {{"ours", q}, {"companion", other->second}, {"error", error}};
    if (std::abs(q) > 1e-12 && std::isfinite(error)) e["rel_error"] = error / std::abs(q);
    out[key] = e;
  }
  return out;
}

// The relative error of `quantity` by the accuracy block's real reference, if it has one.
std::optional<double> reference_error(const json& accuracy, const std::string& quantity) {
  const json errors = accuracy.value("errors", json::object());
  const std::string reference = accuracy.value("reference", "none");
  if (reference == "linear_theory" && quantity == "taylor_D" && errors.contains("taylor_D_final_rel"))
    return errors["taylor_D_final_rel"].get<double>();
  if (reference != "none" && reference != "companion" && errors.contains(quantity + "_rel"))
    return errors[quantity + "_rel"].get<double>();
  return std::nullopt;
}

}  // namespace

void add_companion(json& accuracy, const sim::RunSummary& summary, const FinalValues& final) {
  if (!summary.companion) return;
  const sim::CompanionRun& c = *summary.companion;
  const sim::Scene& sc = c.sibling.scene;
  json block = {{"axis", sim::to_string(c.sibling.axis)}, {"order", c.sibling.order}, {"ratio", c.sibling.ratio},
                {"finer", c.sibling.finer}, {"grid", sc.domain.grid}, {"mesh_n", sc.capsule().mesh.n},
                {"dt", sc.time.dt},
                {"status", c.summary.status == sim::RunSummary::Status::succeeded ? "succeeded"
                           : c.summary.status == sim::RunSummary::Status::cancelled ? "cancelled"
                                                                                    : "failed"},
                {"steps", c.summary.steps}};
  if (std::isfinite(c.summary.wall_s)) block["wall_s"] = c.summary.wall_s;
  if (c.summary.status == sim::RunSummary::Status::succeeded) {
    block["estimates"] = estimates_json(c, final, final_values(c.summary, c.sink, 0));
    block["note"] = std::string("error = |ours - companion| ") + (c.sibling.finer ? "r^p/(r^p - 1)" : "/ (r^p - 1)") +
                    " with the method's formal order p along " + sim::to_string(c.sibling.axis) +
                    ": an estimate of this axis's part of the error only, valid where the two runs are in the "
                    "asymptotic range";
  } else {
    block["error"] = {{"code", c.summary.error_code}, {"message", c.summary.error_message}};
    block["note"] = "the companion did not finish, so there is no estimate";
  }
  accuracy["companion"] = block;
  if (accuracy.value("reference", "none") == "none" && block.contains("estimates")) {
    json errors = json::object();
    for (const auto& [key, e] : block["estimates"].items())
      if (e.contains("rel_error")) errors[key + "_rel"] = e["rel_error"];
    accuracy["reference"] = "companion";
    accuracy["errors"] = errors;
    accuracy["note"] = "estimated from one coarser companion run (accuracy.companion), not measured against a "
                       "reference: read it as the size of the error, within a factor of a few";
  }
}

void add_tolerance_verdict(json& accuracy, const json& error_estimate) {
  if (!error_estimate.is_object() || !error_estimate.contains("tolerance")) return;
  const double tolerance = error_estimate["tolerance"].get<double>();
  const std::string quantity = error_estimate.value("quantity", "taylor_D");
  accuracy["tolerance"] = tolerance;
  accuracy["tolerance_quantity"] = quantity;
  std::optional<double> error = reference_error(accuracy, quantity);
  std::string by = accuracy.value("reference", "none");
  const json::json_pointer estimate("/companion/estimates/" + quantity + "/rel_error");
  if (!error && accuracy.contains(estimate)) {
    error = accuracy.at(estimate).get<double>();
    by = "companion";
  }
  if (!error) return;
  accuracy["tolerance_met"] = *error <= tolerance;
  accuracy["tolerance_reference"] = by;
  accuracy["tolerance_error"] = *error;
}

}  // namespace ghostflow::wire
