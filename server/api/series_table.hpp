#pragma once
// The time series of a job, from its stored samples, as columns: JSON {"seq": [...], "t": [...],
// "taylor_D": [...], ...} or CSV with a header line "seq,t,taylor_D,...". Columns are the ones the
// job asked for (outputs.series), in the order asked, or a chosen subset (?fields=).
#include "store/job_record.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ghostflow::server {

// The sample fields capsule `capsule` of a job records, from its normalised spec: "taylor" ->
// "taylor_D", "element_area" -> "element_area_min", "element_area_max", ... (sim/observables).
std::vector<std::string> series_columns(const nlohmann::json& normalised_spec, std::size_t capsule = 0);
// How many capsules the job has.
std::size_t capsule_count(const nlohmann::json& normalised_spec);

// Capsule `capsule`'s columns (plain names; the rows store capsule c > 0's as "column@c").
struct SeriesTable {
  std::vector<std::string> columns;
  std::vector<SampleRow> rows;
  std::size_t capsule = 0;
};

nlohmann::json to_json(const SeriesTable& table);
std::string to_csv(const SeriesTable& table);

}  // namespace ghostflow::server
