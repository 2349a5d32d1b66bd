#pragma once
// POST /v1/plan {"job": {...}, "tolerance": 0.01, "quantity": "taylor_D"}: the cheapest
// resolution predicted to meet the tolerance (planner.hpp), the runner-ups and the model that
// predicted them; 422 tolerance_unreachable, with the best achievable error and its cost, when
// nothing within this daemon's limits is predicted to.
#include "api/api_context.hpp"
#include "http/api_message.hpp"

namespace ghostflow::server {

ApiResponse plan_job(ApiContext& ctx, const ApiCall& call);

}  // namespace ghostflow::server
