#include "paper_record.hpp"

#include "sim/diagnostics/orientation_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace ghostflow::validation {

namespace {

using json = nlohmann::json;

std::string num(double v, int digits = 4) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string signed_percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2g %%", 100 * v);
  return buf;
}

const json* find(const std::map<std::string, json>& results, const std::string& stem) {
  const auto it = results.find(stem);
  return it == results.end() ? nullptr : &it->second;
}

double wall(const json& r) { return r.value("/accuracy/wall_s"_json_pointer, -1.0); }

// A series column at time t, interpolated; nothing outside the samples.
std::optional<double> at(const json& r, const std::string& column, double t) {
  if (!r.contains("series") || !r["series"].contains(column)) return std::nullopt;
  const auto& ts = r["series"]["t"];
  const auto& vs = r["series"][column];
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double a = ts[i], b = ts[i + 1];
    if (t < a - 1e-9 || t > b + 1e-9) continue;
    const double w = b > a ? std::clamp((t - a) / (b - a), 0.0, 1.0) : 0.0;
    return vs[i].get<double>() + w * (vs[i + 1].get<double>() - vs[i].get<double>());
  }
  return std::nullopt;
}

std::optional<double> final_value(const json& r, const std::string& key) {
  if (r.contains("final") && r["final"].contains(key)) return r["final"][key].get<double>();
  return std::nullopt;
}

// How the capsule moved: the result's "motion" block, or (results written before it existed) the
// same classification run over its inclination series.
std::optional<sim::MotionSummary> motion_of(const json& r) {
  if (r.contains("motion")) {
    sim::MotionSummary m;
    m.regime = r["motion"].value("regime", "");
    m.flips = r["motion"].value("flips", 0);
    m.rotation_deg = r["motion"].value("rotation_deg", 0.0);
    if (r["motion"].contains("flip_period")) m.flip_period = r["motion"]["flip_period"].get<double>();
    return m;
  }
  if (!r.contains("series") || !r["series"].contains("inclination_deg")) return std::nullopt;
  sim::OrientationTracker tracker;
  const auto& t = r["series"]["t"];
  const auto& a = r["series"]["inclination_deg"];
  const json D = r["series"].value("taylor_D", json::array());
  for (std::size_t i = 0; i < t.size() && i < a.size(); ++i)
    tracker.add(t[i], a[i], i < D.size() ? D[i].get<double>() : 1.0);
  return tracker.summary();
}

bool tumbles(const json& r) {
  const auto m = motion_of(r);
  return m && m->tumbling();
}

void paper_comparisons(std::vector<RecordRow>& rows, const std::map<std::string, json>& results) {
  for (const auto& [stem, r] : results) {
    const bool tumbling = tumbles(r);
    if (!r.contains("accuracy") || !r["accuracy"].contains("comparisons")) continue;
    for (const auto& c : r["accuracy"]["comparisons"]) {
      if (c["reference"] != "paper" || !c.contains("ours") || !c.contains("value")) continue;
      const double ours = c["ours"], value = c["value"];
      RecordRow row{c["source"], c["quantity"], num(value), num(ours), "", wall(r), stem};
      if (c["quantity"] == "linear_theory_error") {
        row.paper = num(100 * value, 2) + " %";
        row.ours = num(100 * ours, 2) + " %";
        row.difference = "";  // two errors side by side: their difference is not an error
      } else if (tumbling && c.value("t", 0.0) >= r.value("/final/t"_json_pointer, 0.0) - 1e-9) {
        row.difference = "n/a: tumbles";  // a "steady" value read at the end of a tumbling run
      } else {
        row.difference = c.contains("rel_error") ? signed_percent((ours - value) / std::abs(value))
                                                 : (ours - value >= 0 ? "+" : "") + num(ours - value, 2);
      }
      rows.push_back(std::move(row));
    }
  }
}

// Table I: epsilon = (D^8a - D^4a) / D^4a at G = 0.2.
void table_i(std::vector<RecordRow>& rows, const std::map<std::string, json>& results) {
  const json *box4 = find(results, "table1_box4_G0.2"), *box8 = find(results, "table1_box8_G0.2");
  if (!box4 || !box8) return;
  const double paper[] = {0.92, 1.05, 1.04, 0.99, 0.79};
  for (int i = 0; i < 5; ++i) {
    const double t = 0.25 * (i + 1);
    const auto d4 = at(*box4, "taylor_D", t), d8 = at(*box8, "taylor_D", t);
    if (!d4 || !d8) continue;
    const double eps = 100 * (*d8 - *d4) / *d4;
    rows.push_back({"Table I, gd*t " + num(t), "epsilon (%)", num(paper[i], 3), num(eps, 3),
                    (eps - paper[i] >= 0 ? "+" : "") + num(eps - paper[i], 2) + " pp", wall(*box4) + wall(*box8),
                    "table1_box4_G0.2 + table1_box8_G0.2"});
  }
}

// Fig 3: halving dt on 64^3 changes D(0.292) by 0.56 % in the paper.
void fig3_time_step(std::vector<RecordRow>& rows, const std::map<std::string, json>& results) {
  const json *a = find(results, "fig3_es_sphere_64_dt0.001"), *b = find(results, "fig3_es_sphere_64_dt0.0005");
  if (!a || !b) return;
  const auto da = final_value(*a, "taylor_D"), db = final_value(*b, "taylor_D");
  if (!da || !db) return;
  const double diff = std::abs(*da - *db) / *db;
  rows.push_back({"Fig 3, dt 0.001 vs 0.0005 on 64^3", "|dD|/D at 0.292", "0.56 %", num(100 * diff, 2) + " %", "",
                  wall(*a) + wall(*b), "fig3_es_sphere_64_dt0.001 + _dt0.0005"});
}

// Fig 9: the paper's discoid became unstable before gd*t = 5, with the area up 5.25 %.
void fig9_discoid(std::vector<RecordRow>& rows, const std::map<std::string, json>& results) {
  const json* r = find(results, "fig9_biconcave_G0.583");
  if (!r) return;
  std::string ours = (*r)["status"].get<std::string>();
  if (r->contains("error")) ours += " (" + (*r)["error"].value("code", std::string()) + " at gd*t " +
                                    num((*r)["error"].value("t", -1.0), 3) + ")";
  double area_max = 0;
  if (r->contains("series") && (*r)["series"].contains("area_ratio"))
    for (const auto& v : (*r)["series"]["area_ratio"]) area_max = std::max(area_max, v.get<double>() - 1);
  rows.push_back({"Fig 9, biconcave G 0.583", "outcome by gd*t 5", "unstable (no bending)", ours, "", wall(*r),
                  "fig9_biconcave_G0.583"});
  rows.push_back({"Fig 9, biconcave G 0.583", "area_change, largest", "0.0525", num(area_max, 3),
                  signed_percent((area_max - 0.0525) / 0.0525), wall(*r), "fig9_biconcave_G0.583"});
}

// The paper's open case with what it said was missing: the same discoid with a red cell's bending
// modulus (not a scene of the paper: its rows compare with the paper's unstable run in words).
void fig9_discoid_with_bending(std::vector<RecordRow>& rows, const std::map<std::string, json>& results) {
  const json* r = find(results, "fig9_biconcave_G0.583_bending");
  if (!r || !r->contains("series")) return;
  const json& s = (*r)["series"];
  const auto range = [&](const char* column, std::size_t from) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = from; i < s[column].size(); ++i) {
      lo = std::min(lo, s[column][i].get<double>());
      hi = std::max(hi, s[column][i].get<double>());
    }
    return num(lo, 3) + " .. " + num(hi, 3);
  };
  const std::size_t half = s["t"].size() / 2;
  std::string ours = (*r)["status"].get<std::string>() + " to gd*t " + num((*r)["final"].value("t", 0.0), 3);
  if (r->contains("motion")) ours += ", " + (*r)["motion"].value("regime", std::string()) + ", " +
                                     std::to_string((*r)["motion"].value("flips", 0)) + " flips";
  const std::string entry = "Fig 9 + red-cell bending (kb 0.0027)";
  const std::string stem = "fig9_biconcave_G0.583_bending";
  rows.push_back({entry, "outcome", "unstable without bending, before gd*t 5", ours, "", wall(*r), stem});
  rows.push_back({entry, "E/E0 over the run", "0.676 .. 1.31 (without bending)",
                  range("element_area_min", 0) + " (min) / " + range("element_area_max", 0) + " (max)", "", wall(*r), stem});
  rows.push_back({entry, "taylor_D, second half", "", range("taylor_D", half), "", wall(*r), stem});
  rows.push_back({entry, "inclination_deg, second half", "", range("inclination_deg", half), "", wall(*r), stem});
}

// A trend the paper states in words: `quantity` over the jobs in order should move one way.
void trend(std::vector<RecordRow>& rows, const std::map<std::string, json>& results, const std::string& entry,
           const std::string& quantity, const std::vector<std::string>& stems, bool increasing,
           const std::string& paper_says) {
  std::vector<double> v;
  double w = 0;
  std::vector<std::string> tumbling;
  for (const auto& s : stems) {
    const json* r = find(results, s);
    if (!r) return;
    if (tumbles(*r)) tumbling.push_back(s);
    const auto q = final_value(*r, quantity);
    if (!q) return;
    v.push_back(*q);
    w += wall(*r);
  }
  bool monotone = true;
  for (std::size_t i = 1; i < v.size(); ++i) monotone = monotone && (increasing ? v[i] > v[i - 1] : v[i] < v[i - 1]);
  std::string list;
  for (std::size_t i = 0; i < v.size(); ++i) list += (i ? ", " : "") + num(v[i], 3);
  std::string ours = std::string(monotone ? (increasing ? "increases" : "decreases") : "not monotone") + ": " + list;
  // Ghosts that all tumble, in step (their flips come at the same gd*t), are compared in the same
  // phase of their motion; a mix of tumbling and steady runs cannot be compared at all.
  if (!tumbling.empty() && quantity == "tank_treading_period")
    ours = "n/a: " + std::to_string(tumbling.size()) + " of " + std::to_string(stems.size()) +
           " tumble, and eqs 35-37 need a steady shape";
  else if (tumbling.size() == stems.size())
    ours += " (all tumble, in step: compared at the same gd*t, not at a steady state)";
  else if (!tumbling.empty())
    ours = "n/a: " + std::to_string(tumbling.size()) + " of " + std::to_string(stems.size()) + " tumble: " + list;
  rows.push_back({entry, quantity, paper_says, ours, "", w, stems.front() + " ..."});
}

// Fig 7d and Table V: the paper's ghosts tank-tread at a steady inclination.
void motions(std::vector<RecordRow>& rows, const std::map<std::string, json>& results) {
  for (const auto& [stem, r] : results) {
    if (stem.rfind("fig7_", 0) != 0) continue;
    const auto m = motion_of(r);
    if (!m) continue;
    std::string ours = m->regime;
    if (m->tumbling()) {
      ours += " (" + std::to_string(m->flips) + " flip" + (m->flips == 1 ? "" : "s") + " by gd*t " +
              num(r.value("/final/t"_json_pointer, 0.0), 3);
      if (m->flip_period) ours += ", a half turn every " + num(*m->flip_period, 3);
      ours += ")";
    } else if (const auto th = final_value(r, "inclination_deg")) {
      ours += ", inclination " + num(*th, 3) + " deg";
    }
    rows.push_back({"Fig 7d / Table V, " + stem.substr(5), "motion", "tank-treading, steady inclination", ours, "",
                    wall(r), stem});
  }
}

}  // namespace

std::vector<RecordRow> record_rows(const std::map<std::string, json>& results) {
  std::vector<RecordRow> rows;
  paper_comparisons(rows, results);
  table_i(rows, results);
  fig3_time_step(rows, results);
  trend(rows, results, "Table II, beta 10 sphere, G 0.01 ... 0.5", "area_change",
        {"fig4_es_sphere_G0.01", "fig4_es_sphere_G0.05", "fig4_es_sphere_G0.1", "fig4_es_sphere_G0.2",
         "fig4_es_sphere_G0.5"},
        true, "increases with G");
  const std::vector<std::string> betas = {"fig7_oblate_es_beta10_64", "fig7_oblate_es_beta20_64",
                                          "fig7_oblate_es_beta40_64", "fig7_oblate_es_beta60_64",
                                          "fig7_oblate_es_beta80_64", "fig7_oblate_es_beta100_64"};
  trend(rows, results, "Fig 7a, oblate ghost, beta 10 ... 100, 64^3", "taylor_D", betas, false,
        "decreases monotonically");
  trend(rows, results, "Table III, beta 10 ... 100, 64^3", "area_change", betas, false, "decreases monotonically");
  trend(rows, results, "Table V, beta 10 ... 100, 64^3", "tank_treading_period", betas, false, "decreases");
  motions(rows, results);
  fig9_discoid(rows, results);
  fig9_discoid_with_bending(rows, results);
  return rows;
}

std::string record_markdown(const std::vector<RecordRow>& rows) {
  std::ostringstream md;
  md << "| Entry | Quantity | Paper | Ours | Difference | Our wall time | Job |\n";
  md << "|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md << "| " << r.entry << " | " << r.quantity << " | " << r.paper << " | " << r.ours << " | " << r.difference
       << " | " << (r.wall_s >= 0 ? num(r.wall_s, 3) + " s" : "") << " | " << r.job << " |\n";
  return md.str();
}

}  // namespace ghostflow::validation
