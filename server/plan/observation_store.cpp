#include "plan/observation_store.hpp"

#include "sim/run/companion_run.hpp"
#include "sim/time/time_step_choice.hpp"
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"

#include <cmath>
#include <map>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

// The basis of an axis at the job's own resolution.
double basis_of(ErrorAxis axis, const sim::Scene& sc, double dt, double order) {
  switch (axis) {
    case ErrorAxis::grid: return grid_basis(sc.domain.box / sc.domain.grid);
    case ErrorAxis::mesh: return mesh_basis(sc.capsule().mesh.n);
    case ErrorAxis::dt: return dt_basis(dt, sim::membrane_time_scale(sc), order);
  }
  return 0;
}

std::optional<ErrorAxis> axis_named(const std::string& name) {
  for (const ErrorAxis a : {ErrorAxis::grid, ErrorAxis::mesh, ErrorAxis::dt})
    if (name == to_string(a)) return a;
  return std::nullopt;
}

// Shape, law and Ca of a one-capsule result (several capsules: not modelled).
std::optional<SceneClass> scene_class_of(const json& result) {
  SceneClass cls;
  const json::json_pointer capsule("/spec/capsule");
  if (!result.contains(capsule) || !result.at(capsule).is_object()) return std::nullopt;
  cls.shape = shape_class_of(result.at(capsule));
  cls.law = result.value("/spec/capsule/membrane/law"_json_pointer, std::string());
  cls.Ca = result.value("/derived/Ca"_json_pointer, 0.0);
  if (cls.shape.empty()) return std::nullopt;
  return cls;
}

std::optional<ErrorAxis> refinement_axis_named(const std::string& path) {
  if (path == "domain.grid") return ErrorAxis::grid;
  if (path == "capsule.mesh.n") return ErrorAxis::mesh;
  if (path == "time.dt") return ErrorAxis::dt;
  return std::nullopt;
}

// Inserts observations as rows of `source`; returns how many it took (finite, with a basis).
int insert_observations(Database& db, long long job_id, const char* source, const std::vector<StoredObservation>& rows) {
  auto insert = db.prepare(
      "INSERT OR REPLACE INTO error_observations (job_id, source, axis, quantity, shape, law, ca, basis, axis_order, "
      "rel_error) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  int added = 0;
  for (const auto& r : rows) {
    const auto& o = r.observation;
    if (!(o.basis > 0) || !std::isfinite(o.rel_error)) continue;
    insert.bind_all(job_id, std::string(source), std::string(to_string(o.axis)), r.scene.quantity, r.scene.shape,
                    r.scene.law, r.scene.Ca, o.basis, o.order, o.rel_error);
    insert.run();
    insert.reset();
    ++added;
  }
  return added;
}

}  // namespace

std::string shape_class_of(const json& capsule) {
  return shape_class(capsule.value("/shape/type"_json_pointer, std::string()),
                     capsule.value("/membrane/inflation"_json_pointer, 0.0));
}

std::vector<StoredObservation> sweep_observations(const json& table,
                                                  const std::function<json(const std::string&)>& result_of) {
  std::vector<StoredObservation> out;
  const json axes = table.value("refinement_axes", json::array());
  if (!axes.is_array() || axes.size() != 1 || !axes[0].is_string()) return out;
  const auto axis = refinement_axis_named(axes[0].get<std::string>());
  if (!axis || !table.contains("rows")) return out;
  for (const auto& row : table["rows"]) {
    if (row.value("/accuracy/reference"_json_pointer, std::string()) != "richardson") continue;
    const std::string id = row.value("id", std::string());
    const json result = result_of(id);
    if (!result.is_object() || !result.contains("spec")) continue;
    const auto cls = scene_class_of(result);
    if (!cls) continue;
    const sim::Scene sc = spec::parse_normalised(result["spec"]);
    const double dt = result.value("/runtime/time_step/dt"_json_pointer, sc.time.dt);
    const double order = *axis == ErrorAxis::dt ? sim::formal_order(sim::CompanionAxis::dt, sc.numerics.integrator)
                                                : (*axis == ErrorAxis::grid ? 1.0 : 2.0);
    for (const auto& [quantity, e] : row["accuracy"]["errors"].items()) {
      if (!e.is_number() || !(e.get<double>() > 0)) continue;  // an exact match says nothing about a constant
      StoredObservation o;
      o.scene = *cls;
      o.scene.quantity = quantity;
      o.observation = {*axis, basis_of(*axis, sc, dt, order), order, e.get<double>()};
      o.job_id = std::stoll(id);
      out.push_back(o);
    }
  }
  return out;
}

std::vector<StoredObservation> observations_of(const json& result) {
  std::vector<StoredObservation> out;
  const json::json_pointer companion("/accuracy/companion");
  if (!result.is_object() || !result.contains(companion) || !result.contains("spec")) return out;
  const json& c = result.at(companion);
  const auto axis = axis_named(c.value("axis", ""));
  if (!axis || !c.contains("estimates") || c.value("status", "") != "succeeded") return out;
  const sim::Scene sc = spec::parse_normalised(result["spec"]);
  const double dt = result.value("/runtime/time_step/dt"_json_pointer, sc.time.dt);
  const double order = c.value("order", 1.0);
  const auto cls = scene_class_of(result);
  if (!cls) return out;
  for (const auto& [quantity, e] : c["estimates"].items()) {
    if (!e.contains("rel_error")) continue;
    StoredObservation o;
    o.scene = *cls;
    o.scene.quantity = quantity;
    o.observation = {*axis, basis_of(*axis, sc, dt, order), order, e["rel_error"].get<double>()};
    out.push_back(o);
  }
  return out;
}

int refresh_error_observations(Database& db) {
  // In batches, each read and parsed outside any transaction and then written in a short one: the
  // write lock is never held while results are read, so the workers' writes never wait on a plan.
  // The summaries (the results without their series) are what is read: small, whatever the run.
  constexpr int batch_size = 64;
  int added = 0;
  for (;;) {
    std::vector<std::pair<long long, std::vector<StoredObservation>>> batch;
    {
      auto q = db.prepare(
          "SELECT id, summary FROM jobs WHERE status = 'succeeded' AND result IS NOT NULL "
          "AND id NOT IN (SELECT job_id FROM error_model_scanned) ORDER BY id LIMIT ?1");
      q.bind_all(batch_size);
      while (q.step()) {
        std::vector<StoredObservation> rows;
        try {
          if (!q.is_null(1)) rows = observations_of(json::parse(q.text(1)));
        } catch (const std::exception&) {
          rows.clear();  // a result this version cannot read teaches nothing
        }
        batch.emplace_back(q.integer(0), std::move(rows));
      }
    }
    if (batch.empty()) return added;
    Transaction tx(db);
    auto scanned = db.prepare("INSERT OR IGNORE INTO error_model_scanned (job_id) VALUES (?1)");
    for (const auto& [id, rows] : batch) {
      added += insert_observations(db, id, "companion", rows);
      scanned.bind_all(id);
      scanned.run();
      scanned.reset();
    }
    tx.commit();
  }
}

int refresh_sweep_observations(Database& db,
                               const std::function<std::optional<json>(long long sweep_id)>& finished_table) {
  std::vector<long long> fresh;
  {
    auto q = db.prepare("SELECT id FROM sweeps WHERE id NOT IN (SELECT sweep_id FROM error_model_scanned_sweeps) ORDER BY id");
    while (q.step()) fresh.push_back(q.integer(0));
  }
  int added = 0;
  for (const long long sweep_id : fresh) {
    const std::optional<json> table = finished_table(sweep_id);
    if (!table) continue;  // still running: read when it has finished
    std::map<long long, std::vector<StoredObservation>> by_child;
    try {
      for (auto& o : sweep_observations(*table, [&](const std::string& id) {
             auto q = db.prepare("SELECT summary FROM jobs WHERE id = ?1 AND summary IS NOT NULL");
             q.bind_all(std::stoll(id));
             return q.step() ? json::parse(q.text(0), nullptr, false) : json();
           }))
        by_child[o.job_id].push_back(std::move(o));
    } catch (const std::exception&) {
      by_child.clear();  // a table this version cannot read teaches nothing
    }
    Transaction tx(db);
    for (const auto& [child, rows] : by_child) added += insert_observations(db, child, "richardson", rows);
    db.prepare("INSERT OR IGNORE INTO error_model_scanned_sweeps (sweep_id) VALUES (?1)").bind_all(sweep_id).run();
    tx.commit();
  }
  return added;
}

std::vector<ErrorObservation> similar_observations(Database& db, const SceneClass& scene) {
  std::vector<ErrorObservation> out;
  auto q = db.prepare(
      "SELECT axis, ca, basis, axis_order, rel_error FROM error_observations WHERE shape = ?1 AND law = ?2 AND "
      "quantity = ?3");
  q.bind_all(scene.shape, scene.law, scene.quantity);
  while (q.step()) {
    SceneClass other = scene;
    other.Ca = q.real(1);
    const auto axis = axis_named(q.text(0));
    if (!axis || !similar(scene, other)) continue;
    out.push_back({*axis, q.real(2), q.real(3), q.real(4)});
  }
  return out;
}

}  // namespace ghostflow::server
