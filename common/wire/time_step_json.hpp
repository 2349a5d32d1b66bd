#pragma once
// The time step a run took and why (sim/time_step_choice.hpp), as the result's runtime.time_step
// and the dry run's time_step report it.
#include "sim/time/time_step_choice.hpp"

#include <nlohmann/json.hpp>

namespace ghostflow::wire {

// {dt, source: "job" | "auto", limited_by, explicit_limit, explicit_limit_source, accuracy_limit,
//  solver_limit, inertia_limit}: the limits only where they were computed.
nlohmann::json time_step_json(const sim::TimeStepChoice& c);

}  // namespace ghostflow::wire
