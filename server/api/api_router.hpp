#pragma once
// The /v1 API: a table of (method, path pattern, handler), one line per endpoint, and the
// dispatch from a request to its handler (404 for an unknown path or job id, 405 with Allow for a
// known path with another method). Every /v1 path but /v1/health first needs a valid token where
// the daemon requires one (401), and a path naming a job or sweep of another user answers 404
// (api/access_control.hpp): handlers see only what their caller may see.
#include "api/api_context.hpp"

namespace ghostflow::server {

ApiResponse handle_api(ApiContext& ctx, const ApiRequest& request);
// Whether the request's route is marked heavy (answered on the handler pool); false for a target
// that matches no route, whose 404 is cheap.
bool is_heavy_request(const ApiRequest& request);

}  // namespace ghostflow::server
