#pragma once
// /v1/sweeps: a sweep is one submission ({"sweep": {"domain.grid": [32, 64]}, ...} posted to
// /v1/jobs) expanded into child jobs that share its id. Its children run, fail and are cancelled
// as ordinary jobs; these endpoints show them together and tabulate their results.
#include "api/api_context.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace ghostflow::server {

// POST /v1/jobs with a "sweep" key: every child validated (422 names the child's settings), all
// of them committed in one transaction before the 201, or none.
ApiResponse submit_sweep(ApiContext& ctx, nlohmann::json body, std::optional<long long> query_priority,
                         bool dry_run, const Caller& caller);
ApiResponse list_sweeps(ApiContext& ctx, const ApiCall& call);   // GET  /v1/sweeps
ApiResponse get_sweep(ApiContext& ctx, const ApiCall& call);     // GET  /v1/sweeps/{id}
ApiResponse sweep_table(ApiContext& ctx, const ApiCall& call);   // GET  /v1/sweeps/{id}/table
ApiResponse cancel_sweep(ApiContext& ctx, const ApiCall& call);  // POST /v1/sweeps/{id}/cancel

// 404 for a sweep id that does not exist (or that the caller may not see).
ApiResponse unknown_sweep(long long id);

// The table of a sweep whose children have all finished (the Richardson reference of each child's
// result); nothing while any child is queued or running.
std::optional<nlohmann::json> finished_sweep_table(ApiContext& ctx, long long sweep_id);

}  // namespace ghostflow::server
