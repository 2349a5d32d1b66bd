#pragma once
// The checks the spec layer makes in code (job_spec.cpp, job_checks.cpp) that JSON Schema can
// state, written in it once each, and those it cannot state, in words for the schema's
// description. The generator (job_schema.hpp) adds each rule to the node at its path.
#include <string>
#include <vector>

namespace ghostflow::spec {

struct SchemaRule {
  std::string path;  // JSON pointer of the declared object or field it constrains ("" the job)
  std::string json;  // keys merged into that node; an "allOf" list is appended to the node's
};

const std::vector<SchemaRule>& schema_rules();
// What the daemon alone checks (a comparison of one field with another, a geometry), one phrase
// each.
const std::vector<std::string>& daemon_only_checks();

}  // namespace ghostflow::spec
