#pragma once
// One table of a sweep's results (GET /v1/sweeps/{id}/table, `ghostflow report`): a row per child
// with its settings, status, cost and final values, and, for a refinement sweep, the Richardson
// extrapolation of each quantity and every child's relative error against it.
//
// Refinement axes are the swept paths among domain.grid (h = box/N, formal order 1: the immersed
// boundary method is first order in h), capsule.mesh.n (element size 1/n, formal order 2) and
// time.dt (order 1 for Euler, 2 for RK2). Children that agree on every other axis form a group;
// within a group the error model is additive, q = q* + C_grid h^p + C_dt dt^s + ...: each axis is
// extrapolated along the children whose other refinement axes sit at their finest values, and q*
// is the finest child's value plus the sum of those corrections.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ghostflow::wire {

struct SweepChildOutcome {
  std::string id;
  std::string status;         // queued, running, succeeded, failed, cancelled
  nlohmann::json settings;    // {"domain.grid": 32, ...}
  nlohmann::json result;      // the stored result, or null while it runs
  std::optional<double> wall_s;  // the job's wall time so far (for children without a result)
};

// The quantities a sweep table reports, in column order (keys of a result's "final" block).
const std::vector<std::string>& sweep_quantities();

nlohmann::json sweep_table_json(const std::string& sweep_id, const std::string& name, const nlohmann::json& axes,
                                const std::vector<SweepChildOutcome>& children);

// The Richardson comparisons of one row of a table, put into that child's result: the accuracy
// block gains them, and "richardson" becomes its reference unless linear theory is there.
void add_richardson(nlohmann::json& result, const nlohmann::json& table, const std::string& child_id);

}  // namespace ghostflow::wire
