#pragma once
// GET /v1/examples: the example jobs of schema/examples (and the paper's scenes), as they were
// when the daemon was built, so that a client (the web page's form) can offer them.
#include "api/api_context.hpp"

namespace ghostflow::server {

ApiResponse example_jobs(ApiContext& ctx, const ApiCall& call);  // GET /v1/examples

}  // namespace ghostflow::server
