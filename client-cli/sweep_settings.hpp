#pragma once
// What a sweep child was run with, as text: its swept paths in the order the sweep declares them
// ("axes"; the JSON objects of "settings" come back sorted by name, which is not that order), each
// value as a table cell or as a short label for a plot ("grid 64, dt 0.0005").
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ghostflow::cli {

// The dotted paths of `axes` ([{"path": "domain.grid", "values": [...]}, ...]) in their order.
std::vector<std::string> axis_paths(const nlohmann::json& axes);

// One setting as a cell: numbers as JSON writes them (shortest exact form, so 0.0005 stays
// 0.0005), strings without quotes, "-" when the child lacks it.
std::string setting_text(const nlohmann::json& settings, const std::string& path);

// "domain.grid" -> "grid", "capsule.mesh.n" -> "mesh.n": the last segment, or the last two when
// the last alone is one letter and would not say what it counts.
std::string short_path(const std::string& path);

// "grid 64, dt 0.0005" for the child's `settings` along `paths`.
std::string settings_label(const nlohmann::json& settings, const std::vector<std::string>& paths);

}  // namespace ghostflow::cli
