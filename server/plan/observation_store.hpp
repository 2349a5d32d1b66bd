#pragma once
// The planner's observations in the job store (schema/sql/005_error_observations.sql): refreshed
// from the jobs that finished since the last refresh, so that the model learns from every
// companion run this daemon has finished, and read back for the scenes similar to a plan's.
#include "plan/error_model.hpp"
#include "store/sqlite_db.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace ghostflow::server {

// One observation with what it is about, as stored.
struct StoredObservation {
  SceneClass scene;
  ErrorObservation observation;
};

// The observations one finished result carries: each companion estimate with a relative error.
std::vector<StoredObservation> observations_of(const nlohmann::json& result);

// Reads every succeeded job not yet scanned; returns how many rows it added.
int refresh_error_observations(Database& db);

std::vector<ErrorObservation> similar_observations(Database& db, const SceneClass& scene);

}  // namespace ghostflow::server
