#pragma once
// Sweeps: one submission that expands into a family of jobs, for refinement studies and parameter
// scans. A job may carry
//   "sweep": {"domain.grid": [32, 64], "time.dt": [0.001, 0.0005]}
// whose keys are dotted paths into the job and whose values list the settings to try; the children
// are the Cartesian product (here 4 jobs), each the base job with those values put in place and
// validated by parse_job like any job. Errors name the JSON path of the sweep entry
// ("/sweep/domain.grid/1") or of the child's field, prefixed with the child's settings.
#include "spec_error.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace ghostflow::spec {

// Most children one sweep may expand into (a guard against a typo, not a physical limit).
inline constexpr std::size_t max_sweep_children = 256;

struct SweepChild {
  nlohmann::json job;  // the base job with the swept values in place, without "sweep"
  std::vector<std::pair<std::string, nlohmann::json>> settings;  // (dotted path, value) of this child
};

// The sweep of one job, checked (every key a settable path, every value a non-empty array, at
// most max_sweep_children combinations) but not expanded: child(k) builds one child at a time, so
// that a caller can validate, store and drop each before building the next. A job without
// "sweep" is a plan of one child, itself.
class SweepPlan {
 public:
  // Throws SpecException naming every problem of the "sweep" object.
  explicit SweepPlan(const nlohmann::json& job);
  std::size_t size() const { return count_; }
  // Child k (0 <= k < size()) in a fixed order: the first key varies slowest.
  SweepChild child(std::size_t k) const;

 private:
  nlohmann::json base_;  // the job without "sweep"
  std::vector<std::pair<std::string, nlohmann::json>> axes_;  // (dotted path, values)
  std::size_t count_ = 1;
};

// Every child of `job`, each validated by parse_job. Throws SpecException at the first invalid
// child (its errors, each message prefixed with the child's settings): one bad value is enough
// to refuse the sweep, and the children after it are never built.
std::vector<SweepChild> expand_sweep(const nlohmann::json& job);

// "domain.grid = 64, time.dt = 0.001": how a child is named in error messages.
std::string describe_settings(const SweepChild& child);

// The dotted path as a JSON pointer: "domain.grid" -> "/domain/grid".
std::string dotted_to_pointer(const std::string& dotted);

}  // namespace ghostflow::spec
