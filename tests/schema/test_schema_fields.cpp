// schema/job.schema.json, as `ghostflowd schema` generates it (spec/job_schema.hpp), says what the
// field declarations of common/spec/job_fields.hpp say: each declared field is a property of the
// schema at its JSON path, with the same type, help text, unit, default, bounds and choices, and
// required where the declaration says so; and the schema has no property that is not declared.
#include "schema_files.hpp"
#include "sim/diagnostics/observables.hpp"
#include "spec/job_spec.hpp"

#include <catch2/catch.hpp>

#include <set>

using ghostflow::spec::documented_fields;
using ghostflow::spec::FieldDoc;
using ghostflow::spec::FieldType;
using ghostflow::test::load_json;
using ghostflow::test::source_path;
using json = nlohmann::json;

namespace {

const json& job_schema() {
  static const json schema = load_json(source_path("schema/job.schema.json"));
  return schema;
}

// A schema node with its "$ref" followed; keys written next to the "$ref" (a description) win.
json resolve(const json& node) {
  if (!node.is_object() || !node.contains("$ref")) return node;
  const std::string ref = node["$ref"];
  REQUIRE(ref.rfind("#/", 0) == 0);
  json merged = resolve(job_schema().at(json::json_pointer(ref.substr(1))));
  for (const auto& [key, value] : node.items())
    if (key != "$ref") merged[key] = value;
  return merged;
}

// The schema node of the property at a JSON path ("" is the root), or null when there is none.
json node_at(const std::string& path) {
  json node = resolve(job_schema());
  std::size_t from = 1;
  while (from <= path.size() && !path.empty()) {
    const std::size_t to = std::min(path.find('/', from), path.size());
    const std::string key = path.substr(from, to - from);
    if (!node.contains("properties") || !node["properties"].contains(key)) return nullptr;
    node = resolve(node["properties"][key]);
    from = to + 1;
  }
  return node;
}

std::string parent_of(const std::string& path) { return path.substr(0, path.rfind('/')); }

// The keys of every "required" list of `node` and of the branches that apply with it: allOf,
// then and else always (a field required only for one law or shape counts), oneOf and anyOf
// alternatives only when `alternatives` (G or physical: each is required, unless the other is
// given); "not" and "if" never.
void collect_required(const json& node, bool alternatives, std::set<std::string>& out) {
  if (!node.is_object()) return;
  if (node.contains("required"))
    for (const auto& k : node["required"]) out.insert(k.get<std::string>());
  for (const char* list : {"allOf", "oneOf", "anyOf"})
    if (node.contains(list) && (alternatives || std::string(list) == "allOf"))
      for (const auto& branch : node[list]) collect_required(resolve(branch), alternatives, out);
  for (const char* branch : {"then", "else"})
    if (node.contains(branch)) collect_required(resolve(node[branch]), alternatives, out);
}

void check_bound(const json& node, const std::optional<ghostflow::spec::Bound>& b, const char* inclusive,
                 const char* exclusive) {
  if (!b) {
    CHECK_FALSE(node.contains(inclusive));
    CHECK_FALSE(node.contains(exclusive));
    return;
  }
  const char* key = b->exclusive ? exclusive : inclusive;
  const char* other = b->exclusive ? inclusive : exclusive;
  REQUIRE(node.contains(key));
  CHECK(node[key].get<double>() == b->value);
  CHECK_FALSE(node.contains(other));
}

void collect_properties(const json& node, const std::string& path, std::vector<std::string>& out) {
  if (!node.is_object() || !node.contains("properties")) return;
  for (const auto& [key, value] : node["properties"].items()) {
    out.push_back(path + "/" + key);
    collect_properties(resolve(value), path + "/" + key, out);
  }
}

}  // namespace

TEST_CASE("each declared job field is in job.schema.json with the same type, bounds, choices and default", "[schema]") {
  REQUIRE(documented_fields().size() > 50);
  for (const FieldDoc& f : documented_fields()) {
    INFO(f.path);
    const json node = node_at(f.path);
    REQUIRE(node.is_object());
    if (f.words.empty()) {
      CHECK(node.value("type", "") == ghostflow::spec::to_string(f.type));
    } else {
      // A number that also takes a word ("auto"): both types, the words as the strings' pattern.
      CHECK(node.value("type", json()) == json::array({ghostflow::spec::to_string(f.type), "string"}));
      std::string words;
      for (const auto& w : f.words) words += (words.empty() ? "" : "|") + w;
      CHECK(node.value("pattern", "") == (f.words.size() == 1 ? "^" + words + "$" : "^(" + words + ")$"));
    }

    const std::string description = node.value("description", "");
    CHECK_THAT(description, Catch::Contains(f.help));
    if (!f.unit.empty()) CHECK_THAT(description, Catch::Contains("(unit: " + f.unit + ")"));

    if (f.default_value.is_null()) CHECK_FALSE(node.contains("default"));
    else CHECK(node.value("default", json()) == f.default_value);

    // Bounds and choices of an array field apply to its items.
    const json holder = f.type == FieldType::array ? resolve(node.value("items", json::object())) : node;
    if (f.type == FieldType::array) CHECK(holder.value("type", "") == ghostflow::spec::to_string(f.item_type));
    check_bound(holder, f.min, "minimum", "exclusiveMinimum");
    check_bound(holder, f.max, "maximum", "exclusiveMaximum");
    if (f.choices.empty()) CHECK_FALSE(holder.contains("enum"));
    else CHECK(holder.value("enum", json()) == json(f.choices));
    // Size bounds: of the array itself, of the string itself.
    if (f.max_items) CHECK(node.value("maxItems", 0u) == f.max_items);
    else CHECK_FALSE(node.contains("maxItems"));
    if (f.max_length) CHECK(node.value("maxLength", 0u) == f.max_length);
    else CHECK_FALSE(node.contains("maxLength"));

    // A mandatory field is required somewhere; a field the schema requires outright (not as one
    // of alternatives) is mandatory.
    std::set<std::string> somewhere, outright;
    collect_required(node_at(parent_of(f.path)), true, somewhere);
    collect_required(node_at(parent_of(f.path)), false, outright);
    if (f.required) CHECK(somewhere.count(f.key()) == 1);
    if (outright.count(f.key())) CHECK(f.required);
  }
}

TEST_CASE("job.schema.json has no property that job_fields.hpp does not declare", "[schema]") {
  std::set<std::string> declared;
  for (const FieldDoc& f : documented_fields()) declared.insert(f.path);
  std::vector<std::string> properties;
  collect_properties(resolve(job_schema()), "", properties);
  CHECK(properties.size() == declared.size());
  for (const auto& p : properties) {
    INFO(p);
    CHECK(declared.count(p) == 1);
  }
}

TEST_CASE("job.schema.json refuses unknown keys in every object, as the spec layer does", "[schema]") {
  // additionalProperties false on each object, or on every branch that picks its keys (shape,
  // membrane), matches the spec layer's unknown_field.
  for (const FieldDoc& f : documented_fields()) {
    if (f.type != FieldType::object) continue;
    INFO(f.path);
    const json node = node_at(f.path);
    if (f.path == "/sweep") {
      // Its keys are dotted paths into the job, not fields: the schema bounds their form instead.
      CHECK(node.contains("propertyNames"));
      continue;
    }
    bool closed = node.contains("additionalProperties") && node["additionalProperties"] == false;
    if (!closed && node.contains("allOf")) {
      int branches = 0, closed_branches = 0;
      for (const auto& b : node["allOf"])
        if (b.contains("then")) {
          ++branches;
          closed_branches += b["then"].value("additionalProperties", true) == false ? 1 : 0;
        }
      closed = branches > 0 && branches == closed_branches;
    }
    CHECK(closed);
  }
  CHECK(job_schema()["additionalProperties"] == false);
}

TEST_CASE("result.schema.json has a series property for every observable column and a final property for every final value", "[schema]") {
  const json result = load_json(source_path("schema/result.schema.json"));
  const json& series = result.at("/$defs/series/properties"_json_pointer);
  const json& final_block = result.at("/$defs/final/properties"_json_pointer);
  std::set<std::string> columns{"t"}, finals{"t"};
  for (const auto& o : ghostflow::sim::observables())
    for (const auto& c : o.columns) columns.insert(c);
  for (const auto& k : ghostflow::sim::final_value_keys()) finals.insert(k);
  for (const auto& c : columns) {
    INFO("series column " << c);
    CHECK(series.contains(c));
  }
  for (const auto& [key, value] : series.items()) {
    INFO("schema series property " << key);
    CHECK(columns.count(key) == 1);
  }
  for (const auto& k : finals) {
    INFO("final value " << k);
    CHECK(final_block.contains(k));
  }
  for (const auto& [key, value] : final_block.items()) {
    INFO("schema final property " << key);
    CHECK(finals.count(key) == 1);
  }
}
