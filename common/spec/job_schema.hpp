#pragma once
// The job's JSON Schema (schema/job.schema.json), generated: each declared field (job_fields.hpp)
// becomes a property with its type, bounds, choices, default and help; the fields that apply only
// for some shape or law become one block per value of their selector; "one of the two" pairs
// (G or physical) become alternatives; and the checks the reader makes in code that JSON Schema
// can state come from job_schema_rules.cpp. `ghostflowd schema` writes it.
#include <nlohmann/json.hpp>

namespace ghostflow::spec {

nlohmann::ordered_json job_schema();

}  // namespace ghostflow::spec
