#include "api/series_table.hpp"

#include <utility>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

// outputs.series name -> the sample fields the engine records for it (common/sim/run_diagnostics).
const std::vector<std::pair<std::string, std::vector<std::string>>>& field_names() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> names = {
      {"taylor", {"taylor_D"}},
      {"inclination", {"inclination_deg"}},
      {"area", {"area_ratio"}},
      {"volume", {"volume_ratio"}},
      {"element_area", {"element_area_min", "element_area_max"}},
      {"energy", {"energy"}},
  };
  return names;
}

// Shortest text that reads back as the same double (nlohmann's number formatting).
std::string number_text(double v) { return json(v).dump(); }

}  // namespace

std::vector<std::string> series_columns(const json& normalised_spec) {
  std::vector<std::string> columns;
  const json::json_pointer p("/outputs/series");
  if (!normalised_spec.contains(p)) return columns;
  for (const auto& s : normalised_spec.at(p))
    for (const auto& [name, fields] : field_names())
      if (s == name) columns.insert(columns.end(), fields.begin(), fields.end());
  return columns;
}

json to_json(const SeriesTable& table) {
  json seq = json::array(), t = json::array();
  std::vector<json> cols(table.columns.size(), json::array());
  for (const auto& row : table.rows) {
    seq.push_back(row.seq);
    t.push_back(row.t);
    const json values = json::parse(row.values_json);
    for (std::size_t c = 0; c < table.columns.size(); ++c)
      cols[c].push_back(values.value(table.columns[c], json()));  // null if a sample lacks it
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
      if (const auto it = values.find(c); it != values.end() && it->is_number()) out += number_text(it->get<double>());
    }
    out += "\n";
  }
  return out;
}

}  // namespace ghostflow::server
