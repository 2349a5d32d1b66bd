#pragma once
// The status of one job as GET /v1/jobs/{id} and the list show it:
//   {"id", "name", "status", "priority", "created_at", "started_at", "finished_at" (ISO 8601 UTC),
//    "wall_s", "attempts", "progress": {"step", "steps_total", "t", "t_end", "fraction",
//    "steps_per_s", "eta_s", "wall_s"}, "error": {"code", "message", ...}}
// A key that does not apply (a queued job's started_at, a running job's error) is absent.
#include "store/job_record.hpp"

#include <nlohmann/json.hpp>

namespace ghostflow::server {

nlohmann::json job_json(const JobRecord& job, double now);

}  // namespace ghostflow::server
