#pragma once
// Declared fields and a reader that checks a JSON object against them, in the spirit of deal.II's
// ParameterHandler: each field is declared once, with its JSON path, type, bounds, default, unit
// and help line; the same declaration validates input, fills defaults, and documents the field
// (documented_fields() is the source for a field table or a JSON schema).
//
// The reader never throws: it records every problem as a SpecError naming the field's path and
// carries on, so one pass over a job reports all of its mistakes.
#include "spec_error.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ghostflow::spec {

enum class FieldType { number, integer, string, boolean, array, object };
const char* to_string(FieldType t);

struct Bound {
  double value = 0;
  bool exclusive = false;  // true: value itself is not allowed
};

struct FieldDoc {
  std::string path;                  // JSON pointer, e.g. "/capsule/membrane/G"
  FieldType type = FieldType::number;
  FieldType item_type = FieldType::number;  // arrays: type of each item
  nlohmann::json default_value;      // null: no default
  bool required = false;
  std::optional<Bound> min, max;     // numbers, integers and numeric array items
  std::vector<std::string> choices;  // strings and string array items: the accepted values
  std::vector<std::string> words;    // numbers: words accepted in place of a value ("auto")
  std::size_t max_items = 0;         // arrays: most items accepted (0: no limit)
  std::size_t max_length = 0;        // strings: most bytes accepted (0: no limit)
  std::string unit;                  // "" for dimensionless
  std::string help;                  // one line: what it is, when it applies
  // Where the field applies: only where the field at `selector` (this field's parent or an
  // object above it) holds one of `values`; elsewhere it is an unknown field. The reader reads it
  // only there; the job schema states it once per value.
  struct Selection {
    std::string selector;
    std::vector<std::string> values;
  };
  std::optional<Selection> only_when;
  // The field at this path is given instead of this one: one of the two (G or physical). Where
  // this field's parent is absent, neither is needed.
  std::string instead_of;
  std::string items_like;            // arrays of objects: the path whose fields declare each item

  // Builders, so that a declaration reads as one sentence.
  FieldDoc& gt(double v) { min = Bound{v, true}; return *this; }
  FieldDoc& ge(double v) { min = Bound{v, false}; return *this; }
  FieldDoc& lt(double v) { max = Bound{v, true}; return *this; }
  FieldDoc& le(double v) { max = Bound{v, false}; return *this; }
  FieldDoc& by_default(nlohmann::json v) { default_value = std::move(v); return *this; }
  FieldDoc& mandatory() { required = true; return *this; }
  FieldDoc& one_of(std::vector<std::string> v) { choices = std::move(v); return *this; }
  FieldDoc& of(FieldType t) { item_type = t; return *this; }
  FieldDoc& or_word(std::string w) { words.push_back(std::move(w)); return *this; }
  FieldDoc& in_unit(std::string u) { unit = std::move(u); return *this; }
  FieldDoc& at_most_items(std::size_t n) { max_items = n; return *this; }
  FieldDoc& at_most_chars(std::size_t n) { max_length = n; return *this; }
  FieldDoc& only_for(const FieldDoc& selector, std::vector<std::string> values) {
    only_when = Selection{selector.path, std::move(values)};
    return *this;
  }
  FieldDoc& or_instead(std::string alternative_path) { instead_of = std::move(alternative_path); return *this; }
  FieldDoc& items_declared_by(const FieldDoc& object) { items_like = object.path; return *this; }

  std::string key() const;  // last segment of the path
};

// Starts a declaration; finish it with the builders and hand it to declare().
FieldDoc field(std::string path, FieldType type, std::string help);
// Adds a declaration to the registry and returns it (keep the copy next to the code that reads it).
FieldDoc declare(FieldDoc doc);
// Every declared field, in declaration order.
const std::vector<FieldDoc>& documented_fields();
// The declaration at `path`, or null.
const FieldDoc* declared_field(const std::string& path);
// {path, type, default, minimum, maximum, choices, words, unit, help, required} of one field.
nlohmann::json to_json(const FieldDoc& doc);

// JSON pointer of `key` inside the object at `parent` (escapes '~' and '/').
std::string child_path(const std::string& parent, const std::string& key);
// Shortest readable form of a number for messages ("0.01", "4", "1e+07").
// A value the job gave, quoted back in a message: the shortest text that reads back as the same
// double, so that 0.2000000001 is not shown as 0.2 beside a bound of 0.2.
std::string format_given(double v);
std::string format_number(double v);

// Reads one JSON object. Each getter returns the value if present and valid, the declared default
// if absent, and nothing if absent without a default or invalid (the error is recorded).
//
// A reader knows two paths: where its object is (`path`, what errors name: "/capsules/1") and
// where its fields are declared (`doc_path`: "/capsule"), so that one declaration serves every
// item of an array of objects. They are the same for every object but array items.
class FieldReader {
 public:
  FieldReader(const nlohmann::json& object, std::string path, std::vector<SpecError>& errors,
              std::optional<std::string> doc_path = std::nullopt);

  bool has(const FieldDoc& f) const;
  std::optional<double> number(const FieldDoc& f);
  // The word a number field holds instead of a value (one of f.words), or nothing: then read it
  // with number(), which names the words in its error.
  std::optional<std::string> word(const FieldDoc& f);
  std::optional<int> integer(const FieldDoc& f);
  std::optional<bool> boolean(const FieldDoc& f);
  std::optional<std::string> string(const FieldDoc& f);  // checked against f.choices if any
  std::optional<std::vector<double>> numbers(const FieldDoc& f);
  std::optional<std::vector<std::string>> strings(const FieldDoc& f);
  // Reader of an object-valued field; reads as an empty object when absent or invalid.
  FieldReader object(const FieldDoc& f);
  // Readers of the items of an array of objects, each declared by the fields under
  // f.items_like; nothing when absent (the error is recorded when it is required) or invalid.
  std::optional<std::vector<FieldReader>> objects(const FieldDoc& f);
  // Where a field of this object is in the document (its declared path moved to this object).
  std::string path_of(const FieldDoc& f) const;

  void error(const std::string& path, std::string code, std::string message);
  // Reports every key that no getter asked for as "unknown_field". Call after all getters.
  void finish();

  const std::string& path() const { return path_; }
  std::size_t error_count() const { return errors_->size(); }

 private:
  const nlohmann::json* find(const FieldDoc& f);  // marks the key as known
  void missing(const FieldDoc& f);
  bool check_number(const std::string& path, const FieldDoc& f, const nlohmann::json& v,
                    bool integral);
  bool check_choice(const std::string& path, const FieldDoc& f, const nlohmann::json& v);
  bool check_items(const FieldDoc& f, const nlohmann::json& v);

  const nlohmann::json* object_;  // null when the object is absent or not an object
  std::string path_;
  std::string doc_path_;
  std::vector<SpecError>* errors_;
  std::set<std::string> known_;
};

}  // namespace ghostflow::spec
