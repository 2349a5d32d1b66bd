#pragma once
// A job's VTK snapshots: the listing, and each file (as the run wrote it, as VTK XML, and the
// ParaView collection of them all), for a running job too (up to the snapshot it wrote last).
#include "api/api_context.hpp"

namespace ghostflow::server {

ApiResponse job_snapshots(ApiContext& ctx, const ApiCall& call);      // GET /v1/jobs/{id}/snapshots
ApiResponse job_snapshot_file(ApiContext& ctx, const ApiCall& call);  // GET /v1/jobs/{id}/snapshots/{name}

}  // namespace ghostflow::server
