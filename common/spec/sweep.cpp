#include "sweep.hpp"

#include "field_reader.hpp"
#include "job_spec.hpp"

#include <algorithm>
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
    // Every segment's name is checked, also past an object the job does not have yet: a later
    // "~", "" or "100000000" would otherwise reach the JSON pointer that builds the child.
    if (i + 1 == segments.size()) break;
    if (!node) continue;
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
  for (std::size_t i = 0; i < child.settings.size(); ++i) {
    // A value is quoted in error messages: a long one is cut, so a message stays a line.
    std::string value = child.settings[i].second.dump(-1, ' ', false, json::error_handler_t::replace);
    if (value.size() > 64) value = value.substr(0, 60) + " ...";
    s << (i ? ", " : "") << child.settings[i].first << " = " << value;
  }
  return s.str();
}

std::string dotted_to_pointer(const std::string& dotted) {
  std::string out;
  std::stringstream ss(dotted);
  std::string part;
  while (std::getline(ss, part, '.')) out += "/" + part;
  return out;
}

SweepPlan::SweepPlan(const json& job) {
  if (!job.is_object() || !job.contains("sweep")) {
    base_ = job;
    return;
  }
  const json& sweep = job.at("sweep");
  if (!sweep.is_object() || sweep.empty())
    throw SpecException({{"/sweep", "wrong_type",
                          "must be an object of dotted paths to arrays of values, e.g. "
                          "{\"domain.grid\": [32, 64]}"}});
  std::vector<SpecError> errors;
  for (const auto& [key, values] : sweep.items()) {
    const std::string where = child_path("/sweep", key);
    if (key == "sweep" || key.rfind("sweep.", 0) == 0) {
      report(errors, {where, "invalid_path", "a sweep cannot sweep itself"});
      continue;
    }
    // One priority for the whole sweep: varying it would give a user any priority through one
    // submission, past their ceiling's single check.
    if (key == "priority") {
      report(errors, {where, "invalid_path",
                      "the priority is the queue's, not the job's: give it once for the whole sweep (\"priority\" or "
                      "?priority=)"});
      continue;
    }
    if (const std::string problem = path_problem(job, key); !problem.empty()) {
      report(errors, {where, "invalid_path", problem});
      continue;
    }
    if (!values.is_array() || values.empty()) {
      report(errors, {where, "wrong_type", "must be a non-empty array of the values to try"});
      continue;
    }
    // Two equal values are two identical children: twice the cost, and a refinement table
    // whose "levels" are one level counted twice. Compared as JSON values (16 and 16.0 are equal).
    // Quadratic in the axis length, which the child limit bounds (256).
    if (values.size() <= max_sweep_children)
      for (std::size_t i = 1; i < values.size(); ++i)
        if (std::find(values.begin(), values.begin() + long(i), values[i]) != values.begin() + long(i)) {
          std::string v = values[i].dump(-1, ' ', false, json::error_handler_t::replace);
          if (v.size() > 64) v = v.substr(0, 60) + " ...";
          report(errors, {where, "repeated_value", "lists " + v + " twice: each value once"});
          break;
        }
    // Checked at each factor: the product of many axes would overflow long before it is formed.
    count_ = count_ > max_sweep_children ? count_ : count_ * values.size();
    if (count_ > max_sweep_children) break;
  }
  if (errors.empty() && count_ > max_sweep_children)
    report(errors, {"/sweep", "too_many_children",
                    "expands into more than " + std::to_string(max_sweep_children) + " jobs (the limit)"});
  if (!errors.empty()) throw SpecException(std::move(errors));
  // Copied only once the sweep is known to be small.
  for (const auto& [key, values] : sweep.items()) axes_.emplace_back(key, values);
  base_ = job;
  base_.erase("sweep");
}

SweepChild SweepPlan::child(std::size_t k) const {
  SweepChild c{base_, {}};
  // The last axis varies fastest.
  std::vector<std::size_t> index(axes_.size());
  for (std::size_t a = axes_.size(); a-- > 0;) {
    index[a] = k % axes_[a].second.size();
    k /= axes_[a].second.size();
  }
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    const json& value = axes_[a].second[index[a]];
    c.job[json::json_pointer(dotted_to_pointer(axes_[a].first))] = value;
    c.settings.emplace_back(axes_[a].first, value);
  }
  return c;
}

std::vector<SweepChild> expand_sweep(const json& job) {
  const SweepPlan plan(job);
  if (!job.is_object() || !job.contains("sweep")) return {plan.child(0)};
  std::vector<SweepChild> children;
  children.reserve(plan.size());
  for (std::size_t k = 0; k < plan.size(); ++k) {
    SweepChild child = plan.child(k);
    // Each child must be a valid job on its own; report its errors under its settings.
    try {
      parse_job(child.job);
    } catch (const SpecException& e) {
      std::vector<SpecError> errors = e.errors();
      for (auto& err : errors) err.message = "with " + describe_settings(child) + ": " + err.message;
      throw SpecException(std::move(errors));
    }
    children.push_back(std::move(child));
  }
  return children;
}

}  // namespace ghostflow::spec
