#pragma once
// The parts of the result's JSON Schema (schema/result.schema.json) that follow the engine's
// tables: $defs/series, a column for every observable's column, and $defs/final, a property for
// every final value; and $defs/motion's regime, the motion regimes the engine names.
// `ghostflowd schema` writes them into the schema file.
#include <nlohmann/json.hpp>

namespace ghostflow::wire {

nlohmann::ordered_json series_schema();
nlohmann::ordered_json final_schema();
nlohmann::ordered_json motion_regime_schema();

}  // namespace ghostflow::wire
