#include "sweep_table.hpp"

#include "accuracy_json.hpp"
#include "companion_json.hpp"
#include "sim/diagnostics/observables.hpp"
#include "sim/reference/richardson.hpp"

#include <cmath>
#include <map>
#include <set>

namespace ghostflow::wire {

namespace {

using json = nlohmann::json;

bool is_refinement(const std::string& path) {
  return path == "domain.grid" || path == "capsule.mesh.n" || path == "time.dt";
}

// The refined parameter of a setting, up to a constant factor (only ratios matter).
double h_of(const std::string& path, const json& value) {
  if (!value.is_number()) return NAN;
  const double v = value.get<double>();
  return path == "time.dt" ? v : 1.0 / v;
}

double formal_order(const std::string& path, const json& result) {
  if (path == "capsule.mesh.n") return 2;  // flat-triangle forces: second order in element size
  if (path == "time.dt") {
    const json::json_pointer p("/spec/numerics/integrator");
    return result.contains(p) && result.at(p) == "rk2" ? 2 : 1;
  }
  return 1;  // the immersed boundary grid: first order in h (docs/method.md#physics-notes)
}

// A result's own accuracy, with errors keyed by quantity as in the table.
json own_accuracy(const json& result) {
  if (!result.contains("accuracy")) return {{"reference", "none"}};
  const json& a = result["accuracy"];
  json out = {{"reference", a.value("reference", "none")}, {"errors", json::object()}};
  if (a.contains("errors"))
    for (const auto& [key, value] : a["errors"].items()) {
      std::string q = key;
      if (q == "taylor_D_final_rel") q = "taylor_D";
      else if (q.size() > 4 && q.ends_with("_rel")) q = q.substr(0, q.size() - 4);
      // Only errors of final values (taylor_D_max_rel is a maximum over time: left out).
      const auto& known = sweep_quantities();
      if (std::find(known.begin(), known.end(), q) == known.end()) continue;
      out["errors"][q] = value;
    }
  return out;
}

struct Child {
  std::size_t row;
  const SweepChildOutcome* outcome;
  const json* values;
  double final_t = 0;  // gd*t of the final values
};

// A child's setting of a swept path (null if it has none: a row stored without settings).
const json& setting(const Child* c, const std::string& path) {
  static const json none;
  const auto it = c->outcome->settings.find(path);
  return it == c->outcome->settings.end() ? none : *it;
}

std::string describe_axes(const std::vector<std::string>& axes) {
  std::string s;
  for (std::size_t i = 0; i < axes.size(); ++i) s += (i ? ", " : "") + axes[i];
  return s;
}

}  // namespace

const std::vector<std::string>& sweep_quantities() { return sim::final_value_keys(); }

json sweep_table_json(const std::string& sweep_id, const std::string& name, const json& axes,
                      const std::vector<SweepChildOutcome>& children) {
  std::vector<std::string> refinement;
  for (const auto& a : axes)
    if (is_refinement(a.value("path", "")) && a["values"].size() > 1) refinement.push_back(a["path"]);

  json rows = json::array();
  std::map<std::string, std::vector<Child>> groups;  // by the settings of the other axes
  std::map<std::string, json> group_settings;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const auto& c = children[i];
    json row = {{"id", c.id}, {"status", c.status}, {"settings", c.settings}};
    if (c.wall_s) row["wall_s"] = *c.wall_s;
    if (c.result.is_object()) {
      if (c.result.contains("/accuracy/wall_s"_json_pointer)) row["wall_s"] = c.result["accuracy"]["wall_s"];
      if (c.result.contains("/accuracy/steps"_json_pointer)) row["steps"] = c.result["accuracy"]["steps"];
      if (c.result.contains("error")) row["error"] = c.result["error"];
      if (c.status == "succeeded" && c.result.contains("final") && c.result["final"].is_object()) {
        json values = c.result["final"];
        values.erase("t");
        row["values"] = values;
        row["accuracy"] = own_accuracy(c.result);
      }
    }
    rows.push_back(row);
    if (!rows.back().contains("values")) continue;
    json others = json::object();
    const json settings = c.settings.is_object() ? c.settings : json::object();  // named: items() must not outlive it
    for (const auto& [path, value] : settings.items())
      if (std::find(refinement.begin(), refinement.end(), path) == refinement.end()) others[path] = value;
    groups[others.dump()].push_back({i, &c, nullptr, c.result.value("/final/t"_json_pointer, 0.0)});
    group_settings[others.dump()] = others;
  }
  for (auto& [key, members] : groups)
    for (auto& m : members) m.values = &rows[m.row]["values"];

  json group_out = json::array();
  for (const auto& [key, members] : groups) {
    json extrapolated = json::object(), orders = json::object();
    for (const auto& q : sweep_quantities()) {
      std::vector<const Child*> have;
      for (const auto& m : members)
        if (m.values->contains(q)) have.push_back(&m);
      if (have.size() < 2 || refinement.empty()) continue;
      // Final values are only comparable at one time (a dt sweep whose end is not a multiple of
      // every dt would stop its children at different times).
      bool same_time = true;
      for (const auto* c : have) same_time = same_time && std::abs(c->final_t - have.front()->final_t) < 1e-9;
      if (!same_time) continue;
      std::map<std::string, double> finest;  // smallest h of each refinement axis
      for (const auto& axis : refinement) {
        finest[axis] = INFINITY;
        for (const auto* c : have) finest[axis] = std::min(finest[axis], h_of(axis, setting(c, axis)));
      }
      const auto at_finest = [&](const Child* c, const std::string& except) {
        for (const auto& axis : refinement)
          if (axis != except && h_of(axis, setting(c, axis)) != finest[axis]) return false;
        return true;
      };
      const Child* best = nullptr;
      for (const auto* c : have)
        if (at_finest(c, "")) best = c;
      if (!best) continue;
      const double q_best = (*best->values)[q];
      double q_star = q_best;
      std::size_t corrected = 0;  // axes with an extrapolation: all of them, or no estimate
      json q_orders = json::object();
      for (const auto& axis : refinement) {
        std::vector<sim::RefinementLevel> line;
        for (const auto* c : have)
          if (at_finest(c, axis)) line.push_back({h_of(axis, setting(c, axis)), (*c->values)[q].get<double>()});
        const auto e = sim::richardson(line, formal_order(axis, best->outcome->result));
        if (!e) continue;
        q_star += e->extrapolated - q_best;
        ++corrected;
        json o = {{"used", e->order_used}, {"levels", e->levels}};
        if (e->order_observed) o["observed"] = *e->order_observed;
        q_orders[axis] = o;
      }
      // An axis left without levels (a failed child) would leave its error out of q* unseen.
      if (corrected != refinement.size() || !std::isfinite(q_star)) continue;
      extrapolated[q] = q_star;
      for (const auto& [axis, o] : q_orders.items()) orders[axis][q] = o;
      for (const auto* c : have) {
        json& row = rows[c->row];
        row["extrapolated"][q] = q_star;
        if (std::abs(q_star) > 1e-12) {
          if (!row.contains("richardson_errors")) row["richardson_errors"] = json::object();
          row["richardson_errors"][q] = std::abs((*c->values)[q].get<double>() - q_star) / std::abs(q_star);
        }
      }
    }
    group_out.push_back({{"settings", group_settings[key]}, {"extrapolated", extrapolated}, {"orders", orders}});
  }
  for (auto& row : rows)
    if (row.contains("richardson_errors")) {
      row["accuracy"] = {{"reference", "richardson"}, {"errors", row["richardson_errors"]}};
      row.erase("richardson_errors");
    }

  std::set<std::string> present;
  for (const auto& row : rows)
    if (row.contains("values"))
      for (const auto& [k, v] : row["values"].items()) present.insert(k);
  json quantities = json::array();
  for (const auto& q : sweep_quantities())
    if (present.count(q)) quantities.push_back(q);

  json table = {{"sweep_id", sweep_id}, {"name", name},         {"axes", axes},
                {"refinement_axes", refinement}, {"quantities", quantities}, {"rows", rows},
                {"groups", group_out}};
  if (group_out.size() == 1) {
    table["extrapolated"] = group_out[0]["extrapolated"];
    table["orders"] = group_out[0]["orders"];
  }
  table["note"] =
      refinement.empty()
          ? std::string("no refinement axis (domain.grid, capsule.mesh.n, time.dt) varies: each row's error is "
                        "against its own reference")
          : "errors against the Richardson extrapolation along " + describe_axes(refinement) +
                " (additive error model; the observed order from the three finest levels where it lies in [0.5, 4], "
                "else the formal order: 1 in grid spacing and for Euler, 2 for RK2 and in mesh size); the finest "
                "run's error is the size of the extrapolation, an estimate, not a bound";
  return table;
}

void add_richardson(json& result, const json& table, const std::string& child_id) {
  if (!result.is_object() || !result.contains("accuracy")) return;
  for (const auto& row : table["rows"]) {
    if (row["id"] != child_id || !row.contains("accuracy") || row["accuracy"]["reference"] != "richardson") continue;
    json& a = result["accuracy"];
    const double t = result.value("/final/t"_json_pointer, NAN);
    const std::string source = "Richardson extrapolation of sweep " + table.value("sweep_id", std::string()) +
                               " along " + describe_axes(table["refinement_axes"].get<std::vector<std::string>>());
    json errors = json::object();
    for (const auto& [q, e] : row["accuracy"]["errors"].items()) {
      if (!a.contains("comparisons")) a["comparisons"] = json::array();
      a["comparisons"].push_back(
          comparison_json("richardson", q, t, row["values"][q], row["extrapolated"][q], source));
      errors[q + "_rel"] = e;
    }
    if (a.value("reference", "none") != "linear_theory") {
      a["reference"] = "richardson";
      a["errors"] = errors;
      a["note"] = table["note"];
    }
    // A tolerance is judged again by the better reference the sweep has now given it.
    const json::json_pointer error_estimate("/spec/outputs/error_estimate");
    if (result.contains(error_estimate)) add_tolerance_verdict(a, result.at(error_estimate));
    return;
  }
}

}  // namespace ghostflow::wire
