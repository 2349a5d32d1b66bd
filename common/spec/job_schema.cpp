#include "job_schema.hpp"

#include "field_reader.hpp"
#include "job_fields.hpp"
#include "job_schema_rules.hpp"

#include <algorithm>
#include <stdexcept>

namespace ghostflow::spec {

namespace {

using ojson = nlohmann::ordered_json;

std::string parent_of(const std::string& path) { return path.substr(0, path.rfind('/')); }

// The keys from `from` (an ancestor, "" the job) down to `path`: "/a" and "/a/b/c" give {b, c}.
std::vector<std::string> keys_below(const std::string& from, const std::string& path) {
  if (path.rfind(from + "/", 0) != 0) throw std::logic_error("job schema: " + path + " is not below " + from);
  std::vector<std::string> keys;
  std::size_t at = from.size() + 1;
  while (at <= path.size()) {
    const std::size_t next = std::min(path.find('/', at), path.size());
    keys.push_back(path.substr(at, next - at));
    at = next + 1;
  }
  return keys;
}

std::vector<const FieldDoc*> children_of(const std::string& path) {
  std::vector<const FieldDoc*> out;
  for (const auto& f : documented_fields())
    if (parent_of(f.path) == path) out.push_back(&f);
  return out;
}

// The key of the $defs entry of an object that items of an array are declared by ("capsule").
std::string def_name(const std::string& path) { return path.substr(path.rfind('/') + 1); }

std::string description_of(const FieldDoc& f) { return f.unit.empty() ? f.help : f.help + " (unit: " + f.unit + ")"; }

// A bound as the field's values are written: 8 for an integer, 0.0 for a number.
ojson bound_value(const FieldDoc& f, double v) {
  const bool integral = (f.type == FieldType::array ? f.item_type : f.type) == FieldType::integer;
  return integral ? ojson(static_cast<long long>(v)) : ojson(v);
}

void add_bounds(ojson& node, const FieldDoc& f) {
  if (f.min) node[f.min->exclusive ? "exclusiveMinimum" : "minimum"] = bound_value(f, f.min->value);
  if (f.max) node[f.max->exclusive ? "exclusiveMaximum" : "maximum"] = bound_value(f, f.max->value);
  if (!f.choices.empty()) node["enum"] = f.choices;
}

// Conditions on a path below the node they are written in: the whole chain present, the last key
// absent (where its parents are), the last key present where its parents are.
ojson chain_present(const std::vector<std::string>& keys, std::size_t i = 0) {
  ojson node = {{"required", {keys[i]}}};
  if (i + 1 < keys.size()) node["properties"] = {{keys[i], chain_present(keys, i + 1)}};
  return node;
}
ojson last_absent(const std::vector<std::string>& keys, std::size_t i = 0) {
  if (i + 1 == keys.size()) return {{"not", {{"required", {keys[i]}}}}};
  return {{"properties", {{keys[i], last_absent(keys, i + 1)}}}};
}
ojson last_present(const std::vector<std::string>& keys, std::size_t i = 0) {
  if (i + 1 == keys.size()) return {{"required", {keys[i]}}};
  return {{"properties", {{keys[i], last_present(keys, i + 1)}}}};
}

// f or its alternative (f.instead_of), not both, written at `node_path`.
ojson one_of_the_two(const FieldDoc& f, const std::string& node_path) {
  if (!declared_field(f.instead_of)) throw std::logic_error("job schema: " + f.path + " names an undeclared " + f.instead_of);
  const auto mine = keys_below(node_path, f.path), other = keys_below(node_path, f.instead_of);
  return {{"description", f.path + " or " + f.instead_of + ": one of the two (missing_field / conflicting_fields at " +
                              f.path + ")"},
          {"anyOf", {{{"allOf", {chain_present(other), last_absent(mine)}}}, {{"allOf", {last_absent(other), last_present(mine)}}}}}};
}

// Where a field's one-of-the-two rule is written: in its selector's blocks when it has one, else
// at the deepest object above both fields.
std::string rule_home(const FieldDoc& f) {
  if (f.only_when) return parent_of(f.only_when->selector);
  std::string a = parent_of(f.path);
  while (f.instead_of.rfind(a + "/", 0) != 0) a = parent_of(a);
  return a;
}

bool applies(const FieldDoc& f, const std::string& selector, const std::string& value) {
  if (!f.only_when || f.only_when->selector != selector) return true;
  const auto& v = f.only_when->values;
  return std::find(v.begin(), v.end(), value) != v.end();
}

// Adds the rules of job_schema_rules.cpp written for `path`.
void add_rules(ojson& node, const std::string& path) {
  for (const auto& rule : schema_rules()) {
    if (rule.path != path) continue;
    const ojson parsed = ojson::parse(rule.json);
    for (const auto& [key, value] : parsed.items()) {
      if (key == "allOf")
        for (auto& r : value) node["allOf"].push_back(r);
      else
        node[key] = value;
    }
  }
}

ojson object_node(const std::string& path);

// Whether the object at `path` declares the items of an array (capsule: those of capsules); its
// schema is then written once, under $defs.
bool declares_items(const std::string& path) {
  for (const auto& f : documented_fields())
    if (f.items_like == path) return true;
  return false;
}

ojson field_node(const FieldDoc& f) {
  ojson node;
  if (f.type == FieldType::object && !f.words.empty()) node["type"] = {"object", "string"};
  else if (f.type == FieldType::object) node = object_node(f.path);
  else if (f.words.empty()) node["type"] = to_string(f.type);
  else node["type"] = {to_string(f.type), "string"};
  if (f.type == FieldType::object && !f.words.empty()) {
    ojson inner = object_node(f.path);
    inner.erase("type");
    node.update(inner);
  }
  if (f.type == FieldType::array) {
    if (!f.items_like.empty()) {
      node["minItems"] = 1;  // FieldReader::objects refuses an empty array
      node["items"] = {{"$ref", "#/$defs/" + def_name(f.items_like)}};
    } else {
      ojson items = {{"type", to_string(f.item_type)}};
      add_bounds(items, f);
      node["items"] = items;
    }
    if (f.max_items) node["maxItems"] = f.max_items;
  } else if (f.type != FieldType::object) {
    add_bounds(node, f);
  }
  if (f.max_length) node["maxLength"] = f.max_length;
  if (!f.words.empty()) {
    std::string words;
    for (const auto& w : f.words) words += (words.empty() ? "" : "|") + w;
    node["pattern"] = f.words.size() == 1 ? "^" + words + "$" : "^(" + words + ")$";
  }
  if (!f.default_value.is_null()) node["default"] = ojson::parse(f.default_value.dump());
  node["description"] = description_of(f);
  if (f.type != FieldType::object) add_rules(node, f.path);
  return node;
}

// Fields under `path` restricted by `selector` and not applying for `value`: refused in that block.
ojson restricted_child(const FieldDoc& child, const std::string& selector, const std::string& value) {
  ojson node = true;
  for (const auto& f : documented_fields())
    if (f.path.rfind(child.path + "/", 0) == 0 && !applies(f, selector, value)) {
      if (node.is_boolean()) node = ojson::object();
      node["allOf"].push_back(last_absent(keys_below(child.path, f.path)));
    }
  if (node.is_object() && node["allOf"].size() == 1) return node["allOf"][0];
  return node;
}

// One block per value of the selector `s` (a child of the object at `path`): the keys that apply
// for that value, those it requires, and the one-of-the-two rules of its fields.
ojson selector_blocks(const std::string& path, const FieldDoc& s) {
  ojson blocks = ojson::array();
  for (const auto& value : s.choices) {
    ojson then = ojson::object(), properties = ojson::object(), required = ojson::array(), rules = ojson::array();
    for (const FieldDoc* c : children_of(path)) {
      if (!applies(*c, s.path, value)) continue;
      properties[c->key()] = restricted_child(*c, s.path, value);
      if (c->required && c->only_when && c->instead_of.empty()) required.push_back(c->key());
    }
    for (const auto& f : documented_fields())
      if (f.only_when && f.only_when->selector == s.path && !f.instead_of.empty() && applies(f, s.path, value))
        rules.push_back(one_of_the_two(f, path));
    if (!required.empty()) then["required"] = required;
    then["properties"] = properties;
    then["additionalProperties"] = false;
    if (!rules.empty()) then["allOf"] = rules;
    blocks.push_back({{"if", {{"required", {s.key()}}, {"properties", {{s.key(), {{"const", value}}}}}}}, {"then", then}});
  }
  return blocks;
}

ojson object_node(const std::string& path) {
  ojson node = {{"type", "object"}};
  if (const FieldDoc* self = declared_field(path)) node["description"] = description_of(*self);
  const auto children = children_of(path);
  const FieldDoc* selector = nullptr;
  ojson required = ojson::array(), properties = ojson::object(), all = ojson::array();
  for (const auto& f : documented_fields())
    if (f.only_when && parent_of(f.only_when->selector) == path) selector = declared_field(f.only_when->selector);
  for (const FieldDoc* c : children) {
    if (c->required && !c->only_when && c->instead_of.empty()) required.push_back(c->key());
    properties[c->key()] = declares_items(c->path)
                               ? ojson{{"$ref", "#/$defs/" + def_name(c->path)}, {"description", description_of(*c)}}
                               : field_node(*c);
  }
  for (const auto& f : documented_fields())
    if (!f.instead_of.empty() && !f.only_when && rule_home(f) == path) all.push_back(one_of_the_two(f, path));
  if (!required.empty()) node["required"] = required;
  if (!selector) node["additionalProperties"] = false;
  if (!properties.empty()) node["properties"] = properties;
  if (selector)
    for (auto& b : selector_blocks(path, *selector)) all.push_back(b);
  if (!all.empty()) node["allOf"] = all;
  add_rules(node, path);
  return node;
}

std::string daemon_only_text() {
  std::string out;
  const auto& checks = daemon_only_checks();
  for (std::size_t i = 0; i < checks.size(); ++i) out += (i == 0 ? "" : i + 1 == checks.size() ? ", and " : ", ") + checks[i];
  return out;
}

}  // namespace

nlohmann::ordered_json job_schema() {
  ojson schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"title", "ghostflow job"},
      {"description",
       "A job for ghostflowd (POST /v1/jobs, `ghostflowd run`), generated by `ghostflowd schema` from the field "
       "declarations: every field with its type, bounds, choices and default; unknown keys are refused, as the spec "
       "layer refuses them (unknown_field). Fields that apply only to some shapes or laws are allowed only there. Uses "
       "the subset of 2020-12 that draft-07 validators read the same way (no prefixItems, dependentRequired or "
       "unevaluatedProperties). Not expressible here, checked by the daemon only: " +
           daemon_only_text() + "."}};
  schema.update(object_node(""));
  ojson defs = ojson::object();
  for (const auto& f : documented_fields())
    if (!f.items_like.empty()) {
      ojson def = object_node(f.items_like);
      defs[def_name(f.items_like)] = def;
    }
  if (!defs.empty()) schema["$defs"] = defs;
  return schema;
}

}  // namespace ghostflow::spec
