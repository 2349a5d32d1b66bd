#pragma once
// The "accuracy" block of a result: how wrong this run probably is, against the best reference it
// has, next to what it cost (wall time, steps), so that a user can weigh the two.
//
//   reference    linear_theory (a nearly spherical capsule, G*beta << 1), paper (the number the
//                paper publishes for this very scene), richardson (the extrapolation of a
//                refinement sweep; added by the daemon when the sweep has finished), or none
//   errors       {"<quantity>_rel": relative error} against that reference
//   comparisons  every value compared, from every reference: quantity, t, ours, value, difference,
//                rel_error, source
#include "final_values.hpp"
#include "sim/run/result_sink.hpp"
#include "sim/run/simulation.hpp"

#include <nlohmann/json.hpp>

namespace ghostflow::wire {

nlohmann::json accuracy_json(const sim::RunSummary& summary, const sim::MemorySink& sink, const FinalValues& final);

// One comparison entry; rel_error only where the reference value is not zero.
nlohmann::json comparison_json(const std::string& reference, const std::string& quantity, double t, double ours,
                               double value, const std::string& source);

}  // namespace ghostflow::wire
