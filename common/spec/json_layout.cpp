#include "json_layout.hpp"

namespace ghostflow::spec {

namespace {

using ojson = nlohmann::ordered_json;

std::string one_line(const ojson& v) {
  if (v.is_object()) {
    std::string out = "{";
    for (auto it = v.begin(); it != v.end(); ++it)
      out += (it == v.begin() ? "" : ", ") + ojson(it.key()).dump() + ": " + one_line(it.value());
    return out + "}";
  }
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + one_line(v[i]);
    return out + "]";
  }
  return v.dump();
}

// `v` at indentation `indent`, its first line after `lead` characters already written.
void lay_out(const ojson& v, std::size_t indent, std::size_t lead, std::size_t width, std::string& out) {
  const std::string flat = one_line(v);
  if (!v.is_structured() || v.empty() || lead + flat.size() <= width) {
    out += flat;
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += v.is_object() ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = v.begin(); it != v.end(); ++it, ++i) {
    out += pad;
    std::size_t here = pad.size();
    if (v.is_object()) {
      const std::string key = ojson(it.key()).dump() + ": ";
      out += key;
      here += key.size();
    }
    lay_out(it.value(), indent + 2, here, width, out);
    out += i + 1 < v.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + (v.is_object() ? "}" : "]");
}

}  // namespace

std::string layout_json(const nlohmann::ordered_json& value, std::size_t width) {
  std::string out;
  lay_out(value, 0, 0, width, out);
  return out + "\n";
}

}  // namespace ghostflow::spec
