#include "result_json.hpp"

#include "accuracy_json.hpp"
#include "companion_json.hpp"
#include "final_values.hpp"
#include "sim/diagnostics/observables.hpp"
#include "time_step_json.hpp"

#include <cmath>
#include <set>

namespace ghostflow::wire {

namespace {

using json = nlohmann::json;

bool finite(double v) { return std::isfinite(v); }

// Sets obj[key] only for a finite value: a missing key is honest, a null is a trap for clients.
void put_finite(json& obj, const char* key, double v) {
  if (finite(v)) obj[key] = v;
}

// Capsule c's columns, under their plain names. Columns are every key of that capsule seen in any
// sample; a row that lacks one of them or holds a non-finite value is dropped whole, so that every
// column stays aligned with "t".
json series_json(const std::vector<sim::Sample>& samples, std::size_t capsule) {
  std::set<std::string> columns;
  for (const auto& s : samples)
    for (const auto& [key, value] : s.values)
      if (const auto k = sim::split_capsule_column(key); k.capsule == capsule) columns.insert(k.column);

  json out = {{"t", json::array()}};
  for (const auto& c : columns) out[c] = json::array();
  for (const auto& s : samples) {
    bool ok = finite(s.t);
    for (const auto& c : columns) {
      const auto it = s.values.find(sim::capsule_column(c, capsule));
      ok = ok && it != s.values.end() && finite(it->second);
    }
    if (!ok) continue;
    out["t"].push_back(s.t);
    for (const auto& c : columns) out[c].push_back(s.values.at(sim::capsule_column(c, capsule)));
  }
  return out;
}

json reference_json(const sim::LinearTheoryReference& lt) {
  json t = json::array(), d = json::array();
  for (std::size_t i = 0; i < lt.t.size() && i < lt.taylor_D.size(); ++i)
    if (finite(lt.t[i]) && finite(lt.taylor_D[i])) {
      t.push_back(lt.t[i]);
      d.push_back(lt.taylor_D[i]);
    }
  json error = json::object();
  put_finite(error, "taylor_D_final_rel", lt.taylor_D_final_rel);
  put_finite(error, "taylor_D_max_rel", lt.taylor_D_max_rel);
  return {{"linear_theory", {{"t", t}, {"taylor_D", d}}}, {"error", error}};
}

json histograms_json(const std::vector<std::pair<double, sim::StrainHistogram>>& hs, std::size_t capsule) {
  json out = json::array();
  for (const auto& [t, h] : hs) {
    if (!finite(t) || std::size_t(h.capsule) != capsule) continue;
    json centres = json::array(), weights = json::array();
    for (std::size_t i = 0; i < h.centres.size() && i < h.weights.size(); ++i)
      if (finite(h.centres[i]) && finite(h.weights[i])) {
        centres.push_back(h.centres[i]);
        weights.push_back(h.weights[i]);
      }
    json e = {{"t", t}, {"centres", centres}, {"weights", weights}};
    put_finite(e, "bin_width", h.bin_width);
    out.push_back(e);
  }
  return out;
}

json profiles_json(const std::vector<sim::Profile>& ps, std::size_t capsule) {
  json out = json::array();
  for (const auto& p : ps) {
    if (!finite(p.t) || std::size_t(p.capsule) != capsule) continue;
    json loops = json::array();
    for (const auto& loop : p.loops) {
      json points = json::array();
      for (const auto& q : loop)
        if (finite(q.x()) && finite(q.y())) points.push_back({q.x(), q.y()});
      loops.push_back(points);
    }
    out.push_back({{"t", p.t}, {"loops", loops}});
  }
  return out;
}

json work_json(const sim::WorkCounters& w) {
  return {{"force_evaluations", w.force_evaluations},
          {"spreads", w.spreads},
          {"fluid_solves", w.fluid_solves},
          {"interpolations", w.interpolations},
          {"section_cuts", w.section_cuts},
          {"histograms", w.histograms},
          {"profiles", w.profiles},
          {"snapshots", w.snapshots},
          {"tank_treading", w.tank_treading},
          {"fluid_bytes", w.fluid_bytes},
          {"plane_force_bytes", w.plane_force_bytes}};
}

std::size_t capsule_count(const json& spec);

json error_json(const sim::RunSummary& s, const json& spec) {
  json e = {{"code", s.error_code.empty() ? std::string("failed") : s.error_code},
            {"message", s.error_message}};
  if (s.instability) {
    const auto& i = *s.instability;
    e["step"] = i.step;
    put_finite(e, "t", i.t);
    e["worst_element"] = i.worst_element;
    if (capsule_count(spec) > 1) e["capsule"] = i.capsule;
    if (i.dt_stable_estimate > 0) e["dt_stable_estimate"] = i.dt_stable_estimate;  // 0: not estimated
  }
  return e;
}

json motion_json(const sim::MotionSummary& m) {
  // Finite by construction: the tracker takes only finite angles.
  json motion = {{"regime", m.regime},
                 {"flips", m.flips},
                 {"late_flips", m.late_flips},
                 {"rotation_deg", m.rotation_deg},
                 {"late_inclination_deg", m.round_section ? json::array() : json{m.late_min_deg, m.late_max_deg}}};
  if (m.round_section) motion["round_section"] = true;
  if (m.flip_period) motion["flip_period"] = *m.flip_period;
  if (m.membrane_rotation_deg) {
    motion["membrane_rotation_deg"] = *m.membrane_rotation_deg;
    motion["membrane_half_turns"] = m.membrane_half_turns;
  }
  if (m.membrane_period) motion["membrane_period"] = *m.membrane_period;
  if (m.grid > 0) motion["grid"] = m.grid;
  if (m.volume_change) put_finite(motion, "volume_change", *m.volume_change);
  return motion;
}

// The tank-treading block of a capsule: its period, or why it has none (it tumbled).
std::optional<json> tank_treading_json(const json& spec, const std::optional<sim::MotionSummary>& motion,
                                       const std::optional<sim::TankTreading>& tt) {
  if (tt) {
    json out = {{"elements", tt->elements}};
    put_finite(out, "period", tt->period);
    return out;
  }
  const json::json_pointer asked("/outputs/tank_treading");
  if (motion && motion->tumbling() && spec.contains(asked) && spec.at(asked) == true)
    return json{{"note", "no period: the capsule tumbled (its long axis passed the velocity-gradient "
                         "direction " + std::to_string(motion->flips) +
                         " time(s)), and eqs 35-37 assume a steady shape; see \"motion\""}};
  return std::nullopt;
}

json final_json(const FinalValues& final) {
  json f = {{"t", final.t}};
  for (const auto& [key, value] : final.values) f[key] = value;
  return f;
}

std::size_t capsule_count(const json& spec) {
  return spec.contains("capsules") && spec["capsules"].is_array() ? spec["capsules"].size() : 1;
}

bool asked_for_series(const json& spec) {
  const json::json_pointer p("/outputs/series");
  return spec.contains(p) && spec.at(p).is_array() && !spec.at(p).empty();
}

}  // namespace

const char* to_string(sim::RunSummary::Status s) {
  switch (s) {
    case sim::RunSummary::Status::succeeded: return "succeeded";
    case sim::RunSummary::Status::failed: return "failed";
    case sim::RunSummary::Status::cancelled: return "cancelled";
  }
  return "failed";
}

json result_json(const std::string& id, const json& normalised_spec, const sim::RunSummary& summary,
                 const sim::MemorySink& sink,
                 const std::vector<std::pair<double, std::string>>& snapshot_files) {
  json r = {{"id", id}, {"status", to_string(summary.status)}, {"spec", normalised_spec}};
  if (summary.status != sim::RunSummary::Status::succeeded || !summary.error_code.empty())
    r["error"] = error_json(summary, normalised_spec);

  // Capsule 0 at the top level, as in every one-capsule result; all of them in "capsules" when
  // the job has several.
  const bool wants_series = asked_for_series(normalised_spec) || !sink.samples.empty();
  if (wants_series) r["series"] = series_json(sink.samples, 0);
  if (summary.linear_theory) r["reference"] = reference_json(*summary.linear_theory);
  if (!histograms_json(sink.histograms, 0).empty()) r["histograms"] = histograms_json(sink.histograms, 0);
  if (!profiles_json(sink.profiles, 0).empty()) r["profiles"] = profiles_json(sink.profiles, 0);
  if (!snapshot_files.empty()) {
    json snaps = json::array();
    for (const auto& [t, file] : snapshot_files)
      if (finite(t)) snaps.push_back({{"t", t}, {"file", file}});
    r["snapshots"] = snaps;
  }
  if (summary.motion) r["motion"] = motion_json(*summary.motion);
  if (auto tt = tank_treading_json(normalised_spec, summary.motion, summary.tank_treading)) r["tank_treading"] = *tt;
  const std::size_t capsules = capsule_count(normalised_spec);
  if (capsules > 1) {
    json all = json::array();
    for (std::size_t c = 0; c < capsules; ++c) {
      json e = {{"index", c}};
      if (wants_series) e["series"] = series_json(sink.samples, c);
      const FinalValues fc = final_values(summary, sink, c);
      if (!fc.values.empty()) e["final"] = final_json(fc);
      if (const json h = histograms_json(sink.histograms, c); !h.empty()) e["histograms"] = h;
      if (const json p = profiles_json(sink.profiles, c); !p.empty()) e["profiles"] = p;
      if (c < summary.capsules.size()) {
        const auto& out = summary.capsules[c];
        if (out.motion) e["motion"] = motion_json(*out.motion);
        if (auto tt = tank_treading_json(normalised_spec, out.motion, out.tank_treading)) e["tank_treading"] = *tt;
      }
      all.push_back(e);
    }
    r["capsules"] = all;
  }

  if (!summary.warnings.empty()) r["warnings"] = warnings_json(summary.warnings);

  json runtime = {{"steps", summary.steps}};
  if (summary.time_step.dt > 0) runtime["time_step"] = time_step_json(summary.time_step);
  put_finite(runtime, "wall_s", summary.wall_s);
  put_finite(runtime, "step_ms", summary.step_ms);
  // A run that went on from a checkpoint (after a crash or a restart): its wall_s and steps are
  // the whole run's, this says where it picked up.
  if (summary.resumed_from)
    runtime["resumed_from"] = {{"step", summary.resumed_from->step}, {"t", summary.resumed_from->t}};
  if (const auto& st = summary.implicit) {
    json implicit = {{"solves", st->solves}, {"iterations_total", st->iterations}, {"iterations_max", st->iterations_max}};
    put_finite(implicit, "iterations_mean", st->iterations_mean());
    put_finite(implicit, "residual_max", st->residual_max);
    put_finite(implicit, "tolerance", st->tolerance);
    runtime["implicit"] = implicit;
  }
  r["runtime"] = runtime;
  const FinalValues final = final_values(summary, sink, 0);
  if (!final.values.empty()) r["final"] = final_json(final);
  r["accuracy"] = accuracy_json(summary, sink, final);
  add_companion(r["accuracy"], summary, final);
  const json::json_pointer error_estimate("/outputs/error_estimate");
  if (normalised_spec.contains(error_estimate)) add_tolerance_verdict(r["accuracy"], normalised_spec.at(error_estimate));

  json mesh = {{"nodes", summary.nodes}, {"elements", summary.elements}};
  put_finite(mesh, "element_area_min_max_ratio", summary.mesh_quality.area_ratio);
  r["mesh"] = mesh;

  json derived = json::object();
  put_finite(derived, "G", summary.G);
  put_finite(derived, "Ca", summary.Ca);
  put_finite(derived, "h", summary.h);
  r["derived"] = derived;
  r["work"] = work_json(summary.work);
  return r;
}

json warnings_json(const std::vector<sim::RunWarning>& warnings) {
  json w = json::array();
  for (const auto& warning : warnings) w.push_back({{"code", warning.code}, {"message", warning.message}});
  return w;
}

json spec_error_json(const spec::SpecException& e) {
  json all = json::array();
  for (const auto& err : e.errors())
    all.push_back({{"code", err.code}, {"message", err.message}, {"path", err.path}});
  json first = all.empty() ? json{{"code", "invalid_spec"}, {"message", e.what()}, {"path", ""}} : all[0];
  return {{"error", first}, {"errors", all}};
}

}  // namespace ghostflow::wire
