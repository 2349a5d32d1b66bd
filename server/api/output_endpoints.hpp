#pragma once
// What a job produced: the result JSON of a finished job, and the stored series, histograms and
// profiles (of a running job too, up to its last flush, so a client can follow it).
#include "api/api_context.hpp"

namespace ghostflow::server {

ApiResponse job_result(ApiContext& ctx, const ApiCall& call);      // GET /v1/jobs/{id}/result
ApiResponse job_series(ApiContext& ctx, const ApiCall& call);      // GET /v1/jobs/{id}/series
ApiResponse job_histograms(ApiContext& ctx, const ApiCall& call);  // GET /v1/jobs/{id}/histograms
ApiResponse job_profiles(ApiContext& ctx, const ApiCall& call);    // GET /v1/jobs/{id}/profiles

}  // namespace ghostflow::server
