#include "field_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ghostflow::spec {

namespace {

// Function-local so that declarations at namespace scope in any file may run in any order.
std::vector<FieldDoc>& registry() {
  static std::vector<FieldDoc> fields;
  return fields;
}

const FieldDoc* find_declared(const std::string& path) {
  for (const auto& f : registry())
    if (f.path == path) return &f;
  return nullptr;
}

// Levenshtein distance, to suggest the field a typo meant.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string json_type_name(const nlohmann::json& v) {
  if (v.is_number_integer()) return "integer";
  if (v.is_number()) return "number";
  return v.type_name();
}

std::string bound_text(const char* op_strict, const char* op_loose, const Bound& b) {
  return std::string(b.exclusive ? op_strict : op_loose) + " " + format_number(b.value);
}

}  // namespace

const char* to_string(FieldType t) {
  switch (t) {
    case FieldType::number: return "number";
    case FieldType::integer: return "integer";
    case FieldType::string: return "string";
    case FieldType::boolean: return "boolean";
    case FieldType::array: return "array";
    case FieldType::object: return "object";
  }
  return "?";
}

std::string FieldDoc::key() const { return path.substr(path.rfind('/') + 1); }

FieldDoc field(std::string path, FieldType type, std::string help) {
  FieldDoc d;
  d.path = std::move(path);
  d.type = type;
  d.help = std::move(help);
  return d;
}

FieldDoc declare(FieldDoc doc) {
  registry().push_back(doc);
  return doc;
}

const std::vector<FieldDoc>& documented_fields() { return registry(); }

const FieldDoc* declared_field(const std::string& path) { return find_declared(path); }

nlohmann::json to_json(const FieldDoc& d) {
  nlohmann::json j = {{"path", d.path}, {"type", to_string(d.type)}, {"required", d.required},
                      {"help", d.help}};
  if (d.type == FieldType::array) j["items"] = to_string(d.item_type);
  if (!d.default_value.is_null()) j["default"] = d.default_value;
  if (d.min) j[d.min->exclusive ? "exclusive_minimum" : "minimum"] = d.min->value;
  if (d.max) j[d.max->exclusive ? "exclusive_maximum" : "maximum"] = d.max->value;
  if (!d.choices.empty()) j["enum"] = d.choices;
  if (!d.words.empty()) j["words"] = d.words;
  if (!d.unit.empty()) j["unit"] = d.unit;
  if (d.max_items) j["max_items"] = d.max_items;
  if (d.max_length) j["max_length"] = d.max_length;
  return j;
}

std::string child_path(const std::string& parent, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return parent + "/" + escaped;
}

std::string format_given(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : format_number(v);
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

FieldReader::FieldReader(const nlohmann::json& object, std::string path, std::vector<SpecError>& errors,
                         std::optional<std::string> doc_path)
    : object_(object.is_object() ? &object : nullptr),
      path_(std::move(path)),
      doc_path_(doc_path ? std::move(*doc_path) : path_),
      errors_(&errors) {}

std::string FieldReader::path_of(const FieldDoc& f) const { return child_path(path_, f.key()); }

void FieldReader::error(const std::string& path, std::string code, std::string message) {
  report(*errors_, {path, std::move(code), std::move(message)});
}

bool FieldReader::has(const FieldDoc& f) const {
  return object_ && object_->contains(f.key());
}

const nlohmann::json* FieldReader::find(const FieldDoc& f) {
  const std::string key = f.key();
  known_.insert(key);
  if (!object_) return nullptr;
  auto it = object_->find(key);
  return it == object_->end() ? nullptr : &*it;
}

void FieldReader::missing(const FieldDoc& f) {
  // Inside an absent object only the object itself is reported missing, not each of its fields.
  if (f.required && object_) error(path_of(f), "missing_field", "required field '" + f.key() + "' is missing: " + f.help);
}

bool FieldReader::check_number(const std::string& path, const FieldDoc& f, const nlohmann::json& v,
                               bool integral) {
  if (!v.is_number() || (integral && !v.is_number_integer() &&
                         v.get<double>() != std::floor(v.get<double>()))) {
    std::string words;
    for (const auto& w : f.words) words += " or \"" + w + "\"";
    error(path, "wrong_type",
          std::string("must be ") + (integral ? "an integer" : "a number") + words + " (got " +
              json_type_name(v) + ")");
    return false;
  }
  const double x = v.get<double>();
  if (f.min && (x < f.min->value || (f.min->exclusive && x == f.min->value))) {
    error(path, "out_of_range", "must be " + bound_text(">", ">=", *f.min) + " (got " + format_given(x) + ")");
    return false;
  }
  if (f.max && (x > f.max->value || (f.max->exclusive && x == f.max->value))) {
    error(path, "out_of_range", "must be " + bound_text("<", "<=", *f.max) + " (got " + format_given(x) + ")");
    return false;
  }
  return true;
}

bool FieldReader::check_choice(const std::string& path, const FieldDoc& f, const nlohmann::json& v) {
  if (!v.is_string()) {
    error(path, "wrong_type", "must be a string (got " + json_type_name(v) + ")");
    return false;
  }
  const auto s = v.get<std::string>();
  if (f.max_length && s.size() > f.max_length) {
    error(path, "too_long", "must be at most " + std::to_string(f.max_length) + " bytes long (got " +
                                std::to_string(s.size()) + ")");
    return false;
  }
  if (f.choices.empty()) return true;
  for (const auto& c : f.choices)
    if (c == s) return true;
  std::string list;
  for (const auto& c : f.choices) list += (list.empty() ? "" : ", ") + c;
  error(path, "unknown_value", "'" + (s.size() > 64 ? s.substr(0, 60) + "..." : s) + "' is not one of: " + list);
  return false;
}

bool FieldReader::check_items(const FieldDoc& f, const nlohmann::json& v) {
  if (!f.max_items || v.size() <= f.max_items) return true;
  error(path_of(f), "too_many_items",
        "must have at most " + std::to_string(f.max_items) + " items (got " + std::to_string(v.size()) + ")");
  return false;
}

std::optional<double> FieldReader::number(const FieldDoc& f) {
  const auto* v = find(f);
  if (!v) {
    missing(f);
    if (f.default_value.is_number()) return f.default_value.get<double>();
    return std::nullopt;
  }
  if (!check_number(path_of(f), f, *v, false)) return std::nullopt;
  return v->get<double>();
}

std::optional<std::string> FieldReader::word(const FieldDoc& f) {
  const auto* v = f.words.empty() ? nullptr : find(f);
  if (!v || !v->is_string()) return std::nullopt;
  for (const auto& w : f.words)
    if (v->get_ref<const std::string&>() == w) return w;
  return std::nullopt;
}

std::optional<int> FieldReader::integer(const FieldDoc& f) {
  const auto* v = find(f);
  if (!v) {
    missing(f);
    if (f.default_value.is_number()) return f.default_value.get<int>();
    return std::nullopt;
  }
  if (!check_number(path_of(f), f, *v, true)) return std::nullopt;
  const double x = v->get<double>();
  // Bounds are optional: an unbounded integer could still overflow an int.
  if (std::abs(x) > std::numeric_limits<int>::max()) {
    error(path_of(f), "out_of_range", "integer too large (got " + format_given(x) + ")");
    return std::nullopt;
  }
  return static_cast<int>(x);
}

std::optional<bool> FieldReader::boolean(const FieldDoc& f) {
  const auto* v = find(f);
  if (!v) {
    missing(f);
    if (f.default_value.is_boolean()) return f.default_value.get<bool>();
    return std::nullopt;
  }
  if (!v->is_boolean()) {
    error(path_of(f), "wrong_type", "must be true or false (got " + json_type_name(*v) + ")");
    return std::nullopt;
  }
  return v->get<bool>();
}

std::optional<std::string> FieldReader::string(const FieldDoc& f) {
  const auto* v = find(f);
  if (!v) {
    missing(f);
    if (f.default_value.is_string()) return f.default_value.get<std::string>();
    return std::nullopt;
  }
  if (!check_choice(path_of(f), f, *v)) return std::nullopt;
  return v->get<std::string>();
}

std::optional<std::vector<double>> FieldReader::numbers(const FieldDoc& f) {
  const auto* v = find(f);
  if (!v) {
    missing(f);
    if (f.default_value.is_array()) return f.default_value.get<std::vector<double>>();
    return std::nullopt;
  }
  if (!v->is_array()) {
    error(path_of(f), "wrong_type", "must be an array of numbers (got " + json_type_name(*v) + ")");
    return std::nullopt;
  }
  if (!check_items(f, *v)) return std::nullopt;
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const auto& item = (*v)[i];
    if (check_number(child_path(path_of(f), std::to_string(i)), f, item, f.item_type == FieldType::integer))
      out.push_back(item.get<double>());
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<std::string>> FieldReader::strings(const FieldDoc& f) {
  const auto* v = find(f);
  if (!v) {
    missing(f);
    if (f.default_value.is_array()) return f.default_value.get<std::vector<std::string>>();
    return std::nullopt;
  }
  if (!v->is_array()) {
    error(path_of(f), "wrong_type", "must be an array of strings (got " + json_type_name(*v) + ")");
    return std::nullopt;
  }
  if (!check_items(f, *v)) return std::nullopt;
  std::vector<std::string> out;
  bool ok = true;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const auto& item = (*v)[i];
    if (check_choice(child_path(path_of(f), std::to_string(i)), f, item))
      out.push_back(item.get<std::string>());
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

FieldReader FieldReader::object(const FieldDoc& f) {
  static const nlohmann::json absent;  // null: the sub-reader sees no fields
  const auto* v = find(f);
  if (!v) {
    missing(f);
    return FieldReader(absent, path_of(f), *errors_, f.path);
  }
  if (!v->is_object()) {
    error(path_of(f), "wrong_type", "must be an object (got " + json_type_name(*v) + ")");
    return FieldReader(absent, path_of(f), *errors_, f.path);
  }
  return FieldReader(*v, path_of(f), *errors_, f.path);
}

std::optional<std::vector<FieldReader>> FieldReader::objects(const FieldDoc& f) {
  const std::string& item_doc_path = f.items_like;
  static const nlohmann::json absent;
  const auto* v = find(f);
  if (!v) {
    missing(f);
    return std::nullopt;
  }
  if (!v->is_array() || v->empty()) {
    error(path_of(f), "wrong_type", "must be a non-empty array of objects (got " +
                                        (v->is_array() ? std::string("an empty array") : json_type_name(*v)) + ")");
    return std::nullopt;
  }
  if (!check_items(f, *v)) return std::nullopt;
  std::vector<FieldReader> items;
  bool ok = true;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const std::string where = child_path(path_of(f), std::to_string(i));
    if (!(*v)[i].is_object()) {
      error(where, "wrong_type", "must be an object (got " + json_type_name((*v)[i]) + ")");
      ok = false;
      items.emplace_back(absent, where, *errors_, item_doc_path);
    } else {
      items.emplace_back((*v)[i], where, *errors_, item_doc_path);
    }
  }
  if (!ok) return std::nullopt;
  return items;
}

void FieldReader::finish() {
  if (!object_) return;
  // The declared fields of this object, for the message: read or not, they are what may go here.
  std::vector<std::string> declared;
  for (const auto& f : registry())
    if (f.path.rfind('/') == doc_path_.size() && f.path.compare(0, doc_path_.size(), doc_path_) == 0)
      declared.push_back(f.key());
  std::string list;
  for (const auto& k : declared) list += (list.empty() ? "" : ", ") + k;

  for (const auto& [key, value] : object_->items()) {
    if (errors_->size() > max_reported_errors) break;  // nothing more would be reported
    if (known_.count(key)) continue;
    const std::string path = child_path(path_, key);
    // A declared field that this object's other settings make meaningless (beta for a
    // neo-Hookean law, aspect for a sphere) gets a message saying where it does apply.
    if (const auto* d = find_declared(child_path(doc_path_, key))) {
      error(path, "unknown_field", "'" + key + "' does not apply here (" + d->help + ")");
      continue;
    }
    std::string message = "unknown field '" + (key.size() > 64 ? key.substr(0, 60) + "..." : key) + "'";
    for (const auto& k : declared)
      if (edit_distance(key, k) <= 2) {
        message += "; did you mean '" + k + "'?";
        break;
      }
    error(path, "unknown_field", message + " (fields here: " + list + ")");
  }
}

}  // namespace ghostflow::spec
