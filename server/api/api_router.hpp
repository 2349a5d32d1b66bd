#pragma once
// The /v1 API: a table of (method, path pattern, handler), one line per endpoint, and the
// dispatch from a request to its handler (404 for an unknown path or job id, 405 with Allow for a
// known path with another method).
#include "api/api_context.hpp"

namespace ghostflow::server {

ApiResponse handle_api(ApiContext& ctx, const ApiRequest& request);

}  // namespace ghostflow::server
