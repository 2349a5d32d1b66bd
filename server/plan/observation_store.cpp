#include "plan/observation_store.hpp"

#include "sim/time_step_choice.hpp"
#include "spec/job_spec.hpp"

#include <cmath>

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

}  // namespace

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
  SceneClass cls;
  cls.shape = result.value("/spec/capsule/shape/type"_json_pointer, std::string());
  cls.law = result.value("/spec/capsule/membrane/law"_json_pointer, std::string());
  cls.Ca = result.value("/derived/Ca"_json_pointer, 0.0);
  if (cls.shape.empty()) return out;  // several capsules: not modelled
  for (const auto& [quantity, e] : c["estimates"].items()) {
    if (!e.contains("rel_error")) continue;
    StoredObservation o;
    o.scene = cls;
    o.scene.quantity = quantity;
    o.observation = {*axis, basis_of(*axis, sc, dt, order), order, e["rel_error"].get<double>()};
    out.push_back(o);
  }
  return out;
}

int refresh_error_observations(Database& db) {
  std::vector<std::pair<long long, std::string>> fresh;
  {
    auto q = db.prepare(
        "SELECT id, result FROM jobs WHERE status = 'succeeded' AND result IS NOT NULL "
        "AND id NOT IN (SELECT job_id FROM error_model_scanned) ORDER BY id");
    while (q.step()) fresh.emplace_back(q.integer(0), q.text(1));
  }
  if (fresh.empty()) return 0;
  int added = 0;
  Transaction tx(db);
  auto insert = db.prepare(
      "INSERT OR REPLACE INTO error_observations (job_id, source, axis, quantity, shape, law, ca, basis, axis_order, "
      "rel_error) VALUES (?1, 'companion', ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  auto scanned = db.prepare("INSERT OR IGNORE INTO error_model_scanned (job_id) VALUES (?1)");
  for (const auto& [id, text] : fresh) {
    std::vector<StoredObservation> rows;
    try {
      rows = observations_of(json::parse(text));
    } catch (const std::exception&) {
      rows.clear();  // a result this version cannot read teaches nothing
    }
    for (const auto& r : rows) {
      const auto& o = r.observation;
      if (!(o.basis > 0) || !std::isfinite(o.rel_error)) continue;
      insert.bind_all(id, std::string(to_string(o.axis)), r.scene.quantity, r.scene.shape, r.scene.law, r.scene.Ca,
                      o.basis, o.order, o.rel_error);
      insert.run();
      insert.reset();
      ++added;
    }
    scanned.bind_all(id);
    scanned.run();
    scanned.reset();
  }
  tx.commit();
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
