#pragma once
// Reading a sweep's JSON (GET /v1/sweeps, GET /v1/sweeps/{id}) into what `ghostflow sweeps`,
// `ghostflow sweep` and `submit --wait` of a sweep print: how many children stand where, the
// children as a table with one column per swept path, one progress line for the whole family.
// Nothing here does I/O.
#include "job_view.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

struct SweepCounts {
  long queued = 0, running = 0, succeeded = 0, failed = 0, cancelled = 0;
  long total() const { return queued + running + succeeded + failed + cancelled; }
  long done() const { return succeeded + failed + cancelled; }
};

// From the sweep's "counts", or counted from its "jobs" when the daemon sent no counts.
SweepCounts sweep_counts(const nlohmann::json& sweep);
// "2 succeeded, 1 running, 1 queued": the states that have children, in the order a job goes
// through them last to first; "no jobs" when there are none.
std::string counts_text(const SweepCounts& c);

// Finished: the daemon says so, or no child is queued or running any more.
bool sweep_is_final(const nlohmann::json& sweep);

// The table of GET /v1/sweeps: id, name, status, counts, created (and paging as `list` does).
std::string sweeps_table(const nlohmann::json& answer, int offset = 0);

// GET /v1/sweeps/{id} as a heading line, a table of its children (id, one column per swept path
// headed by the dotted path, status, progress or wall time) and a line per failed child.
std::string sweep_jobs_table(const nlohmann::json& sweep);

// One line for `submit --wait` to redraw: "sweep 3: 2 succeeded, 1 running, 1 queued" and the
// mean fraction done over the children (a finished child counts as done, a queued one as 0).
struct SweepProgress {
  std::string status;
  ProgressView progress;
};
SweepProgress sweep_progress(const nlohmann::json& sweep);

// POST /v1/sweeps/{id}/cancel's answer: "sweep 3: cancelled 2, cancel requested 1".
std::string sweep_cancel_text(const std::string& id, const nlohmann::json& answer);

}  // namespace ghostflow::cli
