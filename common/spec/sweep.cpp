#include "sweep.hpp"

#include "job_spec.hpp"

#include <cctype>
#include <sstream>

namespace ghostflow::spec {
namespace {

using json = nlohmann::json;

// A segment of a sweep path names an object member: a letter or underscore, then letters, digits
// and underscores. No array indices ("outputs.series.3" would resize the array to fit) and none of
// JSON Pointer's escapes.
bool is_member_name(const std::string& segment) {
  if (segment.empty() || std::isdigit(static_cast<unsigned char>(segment[0]))) return false;
  for (const char c : segment)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// Why `dotted` cannot be set in `base`, or "" when it can: each segment a member name, and every
// segment but the last an object (or absent, to be created) in the base job.
std::string path_problem(const json& base, const std::string& dotted) {
  std::stringstream ss(dotted);
  std::string segment;
  const json* node = &base;
  std::vector<std::string> segments;
  while (std::getline(ss, segment, '.')) segments.push_back(segment);
  if (segments.empty() || dotted.back() == '.') return "a sweep key is a dotted path into the job, e.g. \"time.dt\"";
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!is_member_name(segments[i]))
      return "'" + segments[i] + "' is not a field name (letters, digits and _; no array indices)";
    if (i + 1 == segments.size() || !node) break;
    const auto it = node->find(segments[i]);
    if (it == node->end()) {
      node = nullptr;  // created as an object when the child is built
    } else if (!it->is_object()) {
      return "'" + segments[i] + "' is a " + it->type_name() + " in the job, not an object with fields";
    } else {
      node = &*it;
    }
  }
  return "";
}

}  // namespace

std::string describe_settings(const SweepChild& child) {
  std::ostringstream s;
  for (std::size_t i = 0; i < child.settings.size(); ++i)
    s << (i ? ", " : "") << child.settings[i].first << " = " << child.settings[i].second.dump();
  return s.str();
}

std::string dotted_to_pointer(const std::string& dotted) {
  std::string out;
  std::stringstream ss(dotted);
  std::string part;
  while (std::getline(ss, part, '.')) out += "/" + part;
  return out;
}

std::vector<SweepChild> expand_sweep(const json& job) {
  if (!job.is_object() || !job.contains("sweep")) return {SweepChild{job, {}}};
  const json& sweep = job.at("sweep");
  std::vector<SpecError> errors;
  if (!sweep.is_object() || sweep.empty())
    throw SpecException({{"/sweep", "wrong_type",
                          "must be an object of dotted paths to arrays of values, e.g. "
                          "{\"domain.grid\": [32, 64]}"}});
  json base = job;
  base.erase("sweep");
  std::vector<std::pair<std::string, const json*>> axes;
  std::size_t count = 1;
  for (const auto& [key, values] : sweep.items()) {
    const std::string where = "/sweep/" + key;
    if (key == "sweep" || key.rfind("sweep.", 0) == 0) {
      errors.push_back({where, "invalid_path", "a sweep cannot sweep itself"});
      continue;
    }
    if (const std::string problem = path_problem(job, key); !problem.empty()) {
      errors.push_back({where, "invalid_path", problem});
      continue;
    }
    if (!values.is_array() || values.empty()) {
      errors.push_back({where, "wrong_type", "must be a non-empty array of the values to try"});
      continue;
    }
    axes.emplace_back(key, &values);
    // Checked at each factor: the product of many axes would overflow long before it is formed.
    count = count > max_sweep_children ? count : count * values.size();
  }
  if (errors.empty() && count > max_sweep_children)
    errors.push_back({"/sweep", "too_many_children",
                      "expands into more than " + std::to_string(max_sweep_children) + " jobs (the limit)"});
  if (!errors.empty()) throw SpecException(errors);

  std::vector<SweepChild> children;
  children.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    SweepChild child{base, {}};
    std::size_t rest = k;
    // The last axis varies fastest.
    std::vector<std::size_t> index(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      index[a] = rest % axes[a].second->size();
      rest /= axes[a].second->size();
    }
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const json& value = (*axes[a].second)[index[a]];
      child.job[json::json_pointer(dotted_to_pointer(axes[a].first))] = value;
      child.settings.emplace_back(axes[a].first, value);
    }
    // Each child must be a valid job on its own; report its errors under its settings.
    try {
      parse_job(child.job);
    } catch (const SpecException& e) {
      for (const auto& err : e.errors())
        errors.push_back({err.path, err.code, "with " + describe_settings(child) + ": " + err.message});
    }
    children.push_back(std::move(child));
  }
  if (!errors.empty()) throw SpecException(errors);
  return children;
}

}  // namespace ghostflow::spec
