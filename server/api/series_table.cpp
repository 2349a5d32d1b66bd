#include "api/series_table.hpp"

#include "sim/diagnostics/observables.hpp"
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"

#include <utility>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

// Shortest text that reads back as the same double (nlohmann's number formatting).
std::string number_text(double v) { return json(v).dump(); }

}  // namespace

std::vector<std::string> series_columns(const json& normalised_spec, std::size_t capsule) {
  // The normalised spec is a valid job: its scene says which observables, and which of their
  // optional columns, the run records (sim/observables.hpp).
  try {
    const sim::Scene scene = spec::parse_normalised(normalised_spec);
    if (capsule >= scene.capsules.size()) return {};
    return sim::series_columns(scene, capsule);
  } catch (const spec::SpecException&) {
    return {};  // a job stored by an older daemon whose spec no longer parses: no columns known
  }
}

std::size_t capsule_count(const json& normalised_spec) {
  return normalised_spec.contains("capsules") && normalised_spec["capsules"].is_array()
             ? normalised_spec["capsules"].size()
             : 1;
}

json to_json(const SeriesTable& table) {
  json seq = json::array(), t = json::array();
  std::vector<json> cols(table.columns.size(), json::array());
  for (const auto& row : table.rows) {
    seq.push_back(row.seq);
    t.push_back(row.t);
    const json values = json::parse(row.values_json);
    for (std::size_t c = 0; c < table.columns.size(); ++c)
      cols[c].push_back(values.value(sim::capsule_column(table.columns[c], table.capsule), json()));  // null if lacking
  }
  json out = {{"seq", seq}, {"t", t}};
  for (std::size_t c = 0; c < table.columns.size(); ++c) out[table.columns[c]] = std::move(cols[c]);
  return out;
}

std::string to_csv(const SeriesTable& table) {
  std::string out = "seq,t";
  for (const auto& c : table.columns) out += "," + c;
  out += "\n";
  for (const auto& row : table.rows) {
    out += std::to_string(row.seq) + "," + number_text(row.t);
    const json values = json::parse(row.values_json);
    for (const auto& c : table.columns) {
      out += ",";
      if (const auto it = values.find(sim::capsule_column(c, table.capsule)); it != values.end() && it->is_number())
        out += number_text(it->get<double>());
    }
    out += "\n";
  }
  return out;
}

}  // namespace ghostflow::server
