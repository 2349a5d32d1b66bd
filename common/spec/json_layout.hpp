#pragma once
// JSON laid out for people to read and diff (the generated schemas in schema/): a value that fits
// on its line stays on one line, with ", " and ": " between its parts; a longer one opens, one
// member a line, indented by two.
#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::spec {

std::string layout_json(const nlohmann::ordered_json& value, std::size_t width = 120);

}  // namespace ghostflow::spec
