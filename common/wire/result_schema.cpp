#include "wire/result_schema.hpp"

#include "sim/diagnostics/observables.hpp"
#include "sim/diagnostics/orientation_tracker.hpp"

namespace ghostflow::wire {

using ojson = nlohmann::ordered_json;

ojson series_schema() {
  ojson columns = {{"t", {{"$ref", "#/$defs/number_array"}, {"description", "gamma_dot*t of each sample"}}}};
  std::string mapping;
  for (const auto& o : sim::observables()) {
    std::string names;
    for (const auto& c : o.columns) {
      std::string text = o.help + (o.unit.empty() ? "" : " (unit: " + o.unit + ")") + "; outputs.series " + o.name;
      columns[c] = {{"$ref", "#/$defs/number_array"}, {"description", text}};
      names += (names.empty() ? "" : ", ") + c;
    }
    mapping += (mapping.empty() ? "" : "; ") + o.name + " -> " + names;
  }
  return {{"type", "object"},
          {"description", "time series sampled every outputs.every: t and the columns of the observables the job asked "
                          "for (" + mapping + "; a column only where it applies)"},
          {"required", {"t"}},
          {"additionalProperties", false},
          {"properties", columns}};
}

ojson final_schema() {
  ojson values = {{"t", {{"type", "number"}, {"description", "gamma_dot*t of the last sample"}}}};
  for (const auto& v : sim::final_values()) {
    ojson node = {{"type", "number"}};
    if (v.min) node["minimum"] = *v.min;
    if (v.max) node["maximum"] = *v.max;
    node["description"] = v.help;
    values[v.key] = node;
  }
  return {{"type", "object"},
          {"description", "what the run ends with, from the outputs it asked for: changes rather than ratios, so that "
                          "relative errors mean something"},
          {"required", {"t"}},
          {"additionalProperties", false},
          {"properties", values}};
}

ojson motion_regime_schema() {
  ojson names = ojson::array();
  std::string meanings;
  for (const auto& r : sim::motion_regimes()) {
    names.push_back(r.name);
    meanings += (meanings.empty() ? "" : "; ") + std::string(r.name) + ": " + r.meaning;
  }
  return {{"type", "string"}, {"enum", names}, {"description", "from the inclination and the membrane phase: " + meanings}};
}

}  // namespace ghostflow::wire
