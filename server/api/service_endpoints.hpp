#pragma once
// /v1/health (is it up, how busy), /v1/users/me (who the caller is, their quotas and what they
// use of them) and /v1/schema (what a job may contain).
#include "api/api_context.hpp"

namespace ghostflow::server {

ApiResponse health(ApiContext& ctx, const ApiCall& call);       // GET /v1/health
ApiResponse user_me(ApiContext& ctx, const ApiCall& call);      // GET /v1/users/me
ApiResponse job_schema(ApiContext& ctx, const ApiCall& call);   // GET /v1/schema

}  // namespace ghostflow::server
