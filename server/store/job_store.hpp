#pragma once
// The jobs table and its lifecycle, over one SQLite connection (one JobStore per thread). Every
// change of a job's status is one transaction together with its event row and, where it applies,
// the outputs it writes or discards, so that a crash never leaves a job half-moved.
//
//   submit -> queued -> claim_next -> running -> finish -> succeeded | failed | cancelled
//                 ^                     |
//                 +------ requeue ------+   (restart after a crash, shutdown)
#include "store/checkpoint_table.hpp"
#include "store/job_record.hpp"
#include "store/sqlite_db.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::server {

// Who owns a job or sweep: the name of the token's user that submitted it, or nullopt for the
// anonymous user of a daemon without tokens.
using Owner = std::optional<std::string>;
// Whose rows a list shows: nullopt, everyone's; a name, that user's only.
using OwnerFilter = std::optional<std::string>;

struct NewJob {
  std::string name;
  int priority = 0;
  std::string spec;             // JSON as submitted
  std::string normalised_spec;  // JSON
};

// A sweep and its children, submitted together (each child's sweep settings in NewJob).
struct NewSweep {
  std::string name;
  std::string spec;  // JSON as submitted
  std::string axes;  // JSON [{"path", "values"}, ...]
};
struct NewChild {
  NewJob job;
  std::string settings;  // JSON {"domain.grid": 32, ...}
};
struct SubmittedSweep {
  long long id = 0;
  std::vector<long long> job_ids;  // in the order of the children
};

// Who may be given a worker next. --max-running-per-user: an owner with `max_running_per_owner`
// jobs running gets no more while a job of another owner below that waits (0: no such limit).
// `sweep`: only that sweep's children (a Slurm job array, claimed together).
struct ClaimRules {
  int max_running_per_owner = 0;
  std::optional<long long> sweep;
};

struct SweepPage {
  std::vector<SweepRecord> sweeps;
  long long total = 0;
};

struct JobPage {
  std::vector<JobRecord> jobs;
  long long total = 0;  // matching jobs, all pages together
};

class JobStore {
 public:
  // Opens its own connection; the schema must already be migrated (see migrations.hpp).
  explicit JobStore(const std::filesystem::path& db_file, Durability durability = Durability::full);

  // Committed when it returns. Returns the new id.
  long long submit(const NewJob& job, const Owner& owner = std::nullopt);
  // The sweep row and all its children in one transaction: all or nothing. The children belong to
  // the sweep's owner.
  SubmittedSweep submit_sweep(const NewSweep& sweep, const std::vector<NewChild>& children,
                              const Owner& owner = std::nullopt);
  std::optional<JobRecord> find(long long id);
  std::optional<SweepRecord> find_sweep(long long id);
  std::vector<JobRecord> sweep_jobs(long long sweep_id);  // in submission order
  // How many of a sweep's children are in each status (statuses with none are absent).
  std::vector<std::pair<JobStatus, long long>> sweep_counts(long long sweep_id);
  SweepPage list_sweeps(long long limit, long long offset, const OwnerFilter& owner = std::nullopt);  // newest first
  std::optional<std::string> result(long long id);  // result JSON of a finished job
  // The same without its series, histograms and profiles (those of capsules[] too): small
  // whatever the job's length, for sweep tables and the planner.
  std::optional<std::string> summary(long long id);
  // The result with the value at `path` (SQLite's JSON path, "$.accuracy") replaced by `value`
  // (JSON text), made by SQLite without the result ever being parsed here: nullopt when there is
  // no such job or its result is not JSON.
  std::optional<std::string> result_with(long long id, const std::string& path, const std::string& value);
  // A finished sweep's table, once made (nullopt: not kept, or no such sweep); kept only while
  // the sweep has exactly `children` children, all finished.
  std::optional<std::string> finished_table(long long sweep_id);
  void keep_finished_table(long long sweep_id, long long children, const std::string& table);
  // Newest first; an empty `statuses` matches every job.
  JobPage list(const std::vector<JobStatus>& statuses, long long limit, long long offset,
               const OwnerFilter& owner = std::nullopt);
  long long count(JobStatus s);
  // A user's queued and running jobs together (what the per-user quota counts).
  long long count_unfinished(const std::string& owner);
  // One owner's jobs in one status (nullopt: the anonymous user's).
  long long count_of(const Owner& owner, JobStatus s);
  // The owner of a job or a sweep, without reading the row's documents; nullopt when there is no
  // such job or sweep.
  std::optional<Owner> job_owner(long long id);
  std::optional<Owner> sweep_owner(long long id);
  std::vector<JobEvent> events(long long id);
  void add_event(long long id, const std::string& event, const std::string& detail = "");

  // The next queued job becomes running; `detail` goes into the "started" event (which worker,
  // which attempt). The queue's order is fair between owners (the anonymous one counts as one):
  // highest priority first; among equals, the owner with the fewest jobs running, then the one
  // whose last job started longest ago (round-robin), then the oldest job.
  std::optional<JobRecord> claim_next(const std::string& detail, const ClaimRules& rules = {});
  // The same, only if `admit` accepts the next queued job; otherwise it stays queued and nothing
  // is claimed: the queue's head waits (for memory, say) rather than being overtaken.
  std::optional<JobRecord> claim_next_if(const std::string& detail, const std::function<bool(const JobRecord&)>& admit,
                                         const ClaimRules& rules = {});
  // Appends outputs and the latest progress of a running job.
  void write_outputs(long long id, const OutputBatch& batch, const std::string& progress);
  // The last outputs, the terminal status, error and result, in one transaction.
  void finish(long long id, JobStatus status, const OutputBatch& last, const std::string& progress,
              const std::optional<std::string>& error, const std::string& result);
  // The outputs produced up to a checkpoint, the progress and the checkpoint itself, in one
  // transaction: what is stored is always exactly what the checkpoint's state had sent.
  void write_checkpoint(long long id, const OutputBatch& batch, const std::string& progress, const CheckpointRecord& c);
  // The job's latest checkpoint (none once it finished: finish() deletes it).
  std::optional<CheckpointRecord> checkpoint(long long id, bool with_state = true);
  // A checkpoint that cannot be resumed (another format, after an upgrade): it and every output
  // go, and the job runs from t = 0.
  void discard_checkpoint(long long id, const std::string& why);
  // running -> queued. With a checkpoint, the outputs stored after it are deleted and the job
  // resumes from it; without one, all its partial outputs go and it runs again from t = 0.
  void requeue(long long id, const std::string& event);
  // queued -> cancelled; false if the job was not queued.
  bool cancel_queued(long long id, const std::string& error, const std::string& result);
  // running -> cancelled for a job that nothing runs (its worker gave up on a failing store and
  // left it running; the pool says so, not the store): false if it was not running.
  bool cancel_abandoned(long long id, const std::string& error, const std::string& result);

  // Deletes a job that is not running, with its samples, histograms, profiles and events (and its
  // sweep, once that has no child left), in one transaction. A queued job is taken off the queue
  // in the same transaction as a worker's claim would be, so it is either deleted or claimed.
  enum class RemoveOutcome { removed, running, absent };
  RemoveOutcome remove(long long id);
  // Finished jobs (succeeded, failed, cancelled) that ended before `cutoff` (Unix seconds), oldest first.
  std::vector<long long> finished_before(double cutoff);

  // Snapshot files the daemon counted for a job (store/storage_usage.hpp).
  void set_snapshot_bytes(long long id, long long bytes);

  Database& db() { return db_; }

 private:
  Database db_;
};

}  // namespace ghostflow::server
