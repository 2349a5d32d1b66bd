#include "fields_command.hpp"

#include "spec/field_reader.hpp"

#include <iostream>
#include <sstream>

namespace ghostflow::server {
namespace {

std::string bounds_of(const spec::FieldDoc& f) {
  std::ostringstream s;
  if (f.min) s << (f.min->exclusive ? "> " : ">= ") << f.min->value;
  if (f.min && f.max) s << ", ";
  if (f.max) s << (f.max->exclusive ? "< " : "<= ") << f.max->value;
  for (std::size_t i = 0; i < f.choices.size(); ++i) s << (i ? " \\| " : "") << '`' << f.choices[i] << '`';
  for (const auto& w : f.words) s << (s.tellp() > 0 ? " or `" : "`") << w << '`';
  const bool more = f.min || f.max || !f.choices.empty();
  if (f.max_items) s << (more ? "; " : "") << "at most " << f.max_items << " items";
  if (f.max_length) s << (more ? "; " : "") << "at most " << f.max_length << " bytes";
  return s.str();
}

}  // namespace

int fields_command(const std::string& format) {
  const auto& fields = spec::documented_fields();
  if (format == "json") {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& f : fields) all.push_back(spec::to_json(f));
    std::cout << all.dump(2) << "\n";
    return 0;
  }
  std::cout << "| path | type | default | accepted | unit | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& f : fields) {
    std::string def = f.required ? "required" : (f.default_value.is_null() ? "" : f.default_value.dump());
    std::cout << "| `" << f.path << "` | " << spec::to_string(f.type) << " | " << def << " | "
              << bounds_of(f) << " | " << f.unit << " | " << f.help << " |\n";
  }
  return 0;
}

}  // namespace ghostflow::server
