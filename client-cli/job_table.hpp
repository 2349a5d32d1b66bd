#pragma once
// `ghostflow list` as a table a person scans: id, name, status, progress, created.
#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

// From the answer of GET /v1/jobs ({"jobs": [...], "total": n}); says so when there are none,
// and how many more there are when the page does not hold them all.
std::string jobs_table(const nlohmann::json& answer, int offset = 0);

// A job's PROGRESS cell: "42.0 % ETA 12 s" while it runs, "100.0 %" once it succeeded, "-" when
// nothing is known.
std::string progress_cell(const nlohmann::json& job);

}  // namespace ghostflow::cli
