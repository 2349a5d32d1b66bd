#pragma once
// The planner's observations in the job store (schema/sql/005_error_observations.sql and
// 007_sweep_observations.sql): refreshed from the jobs and sweeps that finished since the last
// refresh, so that the model learns from every companion run and every one-axis refinement sweep
// this daemon has finished, and read back for the scenes similar to a plan's.
#include "plan/error_model.hpp"
#include "store/sqlite_db.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ghostflow::server {

// The shape class (error_model.hpp) of a normalised spec's capsule object.
std::string shape_class_of(const nlohmann::json& capsule);

// One observation with what it is about, as stored.
struct StoredObservation {
  SceneClass scene;
  ErrorObservation observation;
  long long job_id = 0;  // a sweep's: the child it is about (0: the result it was read from)
};

// The observations one finished result carries: each companion estimate with a relative error.
std::vector<StoredObservation> observations_of(const nlohmann::json& result);

// The observations a finished sweep's table (wire/sweep_table.hpp) carries when it refines one
// axis: each child's relative error against the Richardson extrapolation, per quantity, at that
// child's resolution. `result_of` gives a child's stored result (its summary will do) by id. Sweeps along several
// axes, or none, give nothing (their errors cannot be told apart by axis).
std::vector<StoredObservation> sweep_observations(const nlohmann::json& table,
                                                  const std::function<nlohmann::json(const std::string&)>& result_of);

// Reads every succeeded job not yet scanned (its summary, in batches, each written in a short
// transaction); returns how many rows it added.
int refresh_error_observations(Database& db);

// Reads every sweep not yet scanned whose table `finished_table` gives (nullopt: a child is still
// queued or running, so it is left for a later refresh); returns how many rows it added.
int refresh_sweep_observations(Database& db,
                               const std::function<std::optional<nlohmann::json>(long long sweep_id)>& finished_table);

std::vector<ErrorObservation> similar_observations(Database& db, const SceneClass& scene);

}  // namespace ghostflow::server
