#include "store/job_store.hpp"

#include "store/output_tables.hpp"
#include "store/storage_usage.hpp"
#include "store/unix_time.hpp"

namespace ghostflow::server {

namespace {

constexpr const char* job_columns =
    "id, name, status, priority, spec, normalised_spec, created_at, started_at, finished_at, error, "
    "progress, attempts, sweep_id, sweep_settings, owner";
constexpr const char* sweep_columns = "id, name, spec, axes, created_at, owner";

// job_columns, each prefixed with a table's alias ("j.id, j.name, ...").
std::string job_columns_of(const std::string& alias) {
  std::string out, column;
  for (const char* c = job_columns;; ++c) {
    if (*c == ',' || *c == '\0') {
      out += (out.empty() ? "" : ", ") + alias + "." + column;
      column.clear();
      if (*c == '\0') break;
    } else if (*c != ' ') {
      column += *c;
    }
  }
  return out;
}

JobRecord read_job(const Statement& st) {
  JobRecord j;
  j.id = st.integer(0);
  j.name = st.text(1);
  j.status = job_status_from(st.text(2)).value_or(JobStatus::failed);
  j.priority = int(st.integer(3));
  j.spec = st.text(4);
  j.normalised_spec = st.text(5);
  j.created_at = st.real(6);
  j.started_at = st.optional_real(7);
  j.finished_at = st.optional_real(8);
  j.error = st.optional_text(9);
  j.progress = st.optional_text(10);
  j.attempts = int(st.integer(11));
  if (!st.is_null(12)) j.sweep_id = st.integer(12);
  j.sweep_settings = st.optional_text(13);
  j.owner = st.optional_text(14);
  return j;
}

SweepRecord read_sweep(const Statement& st) {
  return {st.integer(0), st.text(1), st.text(2), st.text(3), st.real(4), st.optional_text(5)};
}

// "owner = ?N" for one user's rows, or "1" for everyone's.
std::string owner_filter(const OwnerFilter& owner, int param) {
  return owner ? "owner = ?" + std::to_string(param) : "1";
}

std::optional<Owner> owner_in(Database& db, const char* sql, long long id) {
  auto st = db.prepare(sql);
  st.bind_all(id);
  if (!st.step()) return std::nullopt;
  return Owner(st.optional_text(0));
}

// The result without its time series, histograms and profiles (schema/sql/010_result_summaries.sql,
// which fills the column for older rows with the same expression).
constexpr const char* summary_of_result = R"sql(
  CASE WHEN json_valid(result) THEN
    CASE WHEN json_type(result, '$.capsules') = 'array' THEN
      json_set(json_remove(result, '$.series', '$.histograms', '$.profiles'), '$.capsules',
               json((SELECT json_group_array(json(json_remove(value, '$.series', '$.histograms', '$.profiles')))
                     FROM json_each(result, '$.capsules'))))
    ELSE json_remove(result, '$.series', '$.histograms', '$.profiles') END
  END)sql";

void write_summary(Database& db, long long id) {
  db.prepare(std::string("UPDATE jobs SET summary = ") + summary_of_result + " WHERE id = ?1").bind_all(id).run();
}

// A job deleted meanwhile (DELETE racing a cancel or a worker's last event) gets no event, instead
// of a foreign-key error: its history went with it.
void insert_event(Database& db, long long id, double at, const std::string& event, const std::string& detail) {
  db.prepare("INSERT INTO events (job_id, at, event, detail) SELECT ?1, ?2, ?3, ?4 WHERE EXISTS "
             "(SELECT 1 FROM jobs WHERE id = ?1)")
      .bind_all(id, at, event, detail)
      .run();
}

// "status IN (?, ?, ...)" for the given statuses, or "1" for all of them.
std::string status_filter(const std::vector<JobStatus>& statuses, int first_param) {
  if (statuses.empty()) return "1";
  std::string s = "status IN (";
  for (std::size_t i = 0; i < statuses.size(); ++i)
    s += (i ? ", ?" : "?") + std::to_string(first_param + int(i));
  return s + ")";
}

void bind_statuses(Statement& st, const std::vector<JobStatus>& statuses, int first_param) {
  for (std::size_t i = 0; i < statuses.size(); ++i) st.bind(first_param + int(i), to_string(statuses[i]));
}

void requeue_in(Database& db, long long id, double now, const std::string& event) {
  std::string detail = "partial outputs discarded; the job runs again from t = 0";
  const auto c = read_checkpoint(db, id, false);
  if (c) {
    delete_outputs_after(db, id, *c);
    detail = "it resumes from its checkpoint at step " + std::to_string(c->step) + " (gamma_dot t = " +
             std::to_string(c->t) + "); outputs after it discarded";
  } else {
    delete_outputs(db, id);
  }
  // A job that resumes shows its checkpoint's progress while it waits, not 0: the step and time it
  // will go on from, out of the same steps (the rate, ETA and companion phase of the lost run go).
  db.prepare(
        "UPDATE jobs SET status = 'queued', started_at = NULL, finished_at = NULL, error = NULL, result = NULL, "
        "summary = NULL, progress = CASE WHEN ?2 IS NOT NULL AND json_valid(progress) AND "
        "json_extract(progress, '$.steps_total') > 0 THEN json_set(json_remove(progress, '$.steps_per_s', '$.eta_s', "
        "'$.phase', '$.companion_t'), '$.step', ?2, '$.t', ?3, '$.fraction', CAST(?2 AS REAL) / "
        "json_extract(progress, '$.steps_total')) END WHERE id = ?1")
      .bind_all(id, c ? std::optional<long long>(c->step) : std::nullopt, c ? std::optional<double>(c->t) : std::nullopt)
      .run();
  recount_stored_bytes(db, id);
  insert_event(db, id, now, event, detail);
}

}  // namespace

JobStore::JobStore(const std::filesystem::path& db_file, Durability durability) : db_(db_file, durability) {}

long long JobStore::submit(const NewJob& job, const Owner& owner) {
  const double now = unix_now();
  Transaction tx(db_);
  db_.prepare(
         "INSERT INTO jobs (name, status, priority, spec, normalised_spec, created_at, owner) "
         "VALUES (?1, 'queued', ?2, ?3, ?4, ?5, ?6)")
      .bind_all(job.name, job.priority, job.spec, job.normalised_spec, now, owner)
      .run();
  const long long id = db_.last_insert_rowid();
  insert_event(db_, id, now, "submitted", "priority " + std::to_string(job.priority));
  tx.commit();
  return id;
}

SubmittedSweep JobStore::submit_sweep(const NewSweep& sweep, const std::vector<NewChild>& children,
                                      const Owner& owner) {
  const double now = unix_now();
  SubmittedSweep out;
  Transaction tx(db_);
  db_.prepare("INSERT INTO sweeps (name, spec, axes, created_at, owner) VALUES (?1, ?2, ?3, ?4, ?5)")
      .bind_all(sweep.name, sweep.spec, sweep.axes, now, owner)
      .run();
  out.id = db_.last_insert_rowid();
  auto insert = db_.prepare(
      "INSERT INTO jobs (name, status, priority, spec, normalised_spec, created_at, sweep_id, sweep_settings, owner) "
      "VALUES (?1, 'queued', ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  for (const auto& c : children) {
    insert.bind_all(c.job.name, c.job.priority, c.job.spec, c.job.normalised_spec, now, out.id, c.settings, owner)
        .run();
    insert.reset();
    const long long id = db_.last_insert_rowid();
    out.job_ids.push_back(id);
    insert_event(db_, id, now, "submitted",
                 "priority " + std::to_string(c.job.priority) + ", sweep " + std::to_string(out.id) + ": " + c.settings);
  }
  tx.commit();
  return out;
}

std::optional<SweepRecord> JobStore::find_sweep(long long id) {
  auto st = db_.prepare(std::string("SELECT ") + sweep_columns + " FROM sweeps WHERE id = ?1");
  st.bind_all(id);
  if (!st.step()) return std::nullopt;
  return read_sweep(st);
}

std::vector<JobRecord> JobStore::sweep_jobs(long long sweep_id) {
  auto st = db_.prepare(std::string("SELECT ") + job_columns + " FROM jobs WHERE sweep_id = ?1 ORDER BY id");
  st.bind_all(sweep_id);
  std::vector<JobRecord> out;
  while (st.step()) out.push_back(read_job(st));
  return out;
}

std::vector<std::pair<JobStatus, long long>> JobStore::sweep_counts(long long sweep_id) {
  auto st = db_.prepare("SELECT status, count(*) FROM jobs WHERE sweep_id = ?1 GROUP BY status");
  st.bind_all(sweep_id);
  std::vector<std::pair<JobStatus, long long>> out;
  while (st.step())
    if (const auto status = job_status_from(st.text(0))) out.emplace_back(*status, st.integer(1));
  return out;
}

SweepPage JobStore::list_sweeps(long long limit, long long offset, const OwnerFilter& owner) {
  SweepPage page;
  db_.exec("BEGIN");
  try {
    auto count = db_.prepare("SELECT count(*) FROM sweeps WHERE " + owner_filter(owner, 3));
    if (owner) count.bind(3, *owner);
    if (count.step()) page.total = count.integer(0);
    auto st = db_.prepare(std::string("SELECT ") + sweep_columns + " FROM sweeps WHERE " + owner_filter(owner, 3) +
                          " ORDER BY id DESC LIMIT ?1 OFFSET ?2");
    st.bind_all(limit, offset);
    if (owner) st.bind(3, *owner);
    while (st.step()) page.sweeps.push_back(read_sweep(st));
  } catch (...) {
    db_.exec("ROLLBACK");
    throw;
  }
  db_.exec("COMMIT");
  return page;
}

std::optional<JobRecord> JobStore::find(long long id) {
  auto st = db_.prepare(std::string("SELECT ") + job_columns + " FROM jobs WHERE id = ?1");
  st.bind_all(id);
  if (!st.step()) return std::nullopt;
  return read_job(st);
}

std::optional<std::string> JobStore::result(long long id) {
  auto st = db_.prepare("SELECT result FROM jobs WHERE id = ?1");
  st.bind_all(id);
  if (!st.step()) return std::nullopt;
  return st.optional_text(0);
}

std::optional<std::string> JobStore::summary(long long id) {
  auto st = db_.prepare("SELECT summary FROM jobs WHERE id = ?1");
  st.bind_all(id);
  if (!st.step()) return std::nullopt;
  return st.optional_text(0);
}

JobPage JobStore::list(const std::vector<JobStatus>& statuses, long long limit, long long offset,
                       const OwnerFilter& owner) {
  JobPage page;
  const int n = int(statuses.size());
  // ?1..?n the statuses, then limit, offset and the owner.
  const std::string where = " WHERE " + status_filter(statuses, 1) + " AND " + owner_filter(owner, n + 3);
  // Count and page in one read transaction, so that `total` and the page agree.
  db_.exec("BEGIN");
  try {
    auto count = db_.prepare("SELECT count(*) FROM jobs" + where);
    bind_statuses(count, statuses, 1);
    if (owner) count.bind(n + 3, *owner);
    if (count.step()) page.total = count.integer(0);

    auto st = db_.prepare(std::string("SELECT ") + job_columns + " FROM jobs" + where + " ORDER BY id DESC LIMIT ?" +
                          std::to_string(n + 1) + " OFFSET ?" + std::to_string(n + 2));
    bind_statuses(st, statuses, 1);
    st.bind(n + 1, limit).bind(n + 2, offset);
    if (owner) st.bind(n + 3, *owner);
    while (st.step()) page.jobs.push_back(read_job(st));
  } catch (...) {
    db_.exec("ROLLBACK");
    throw;
  }
  db_.exec("COMMIT");
  return page;
}

long long JobStore::count(JobStatus s) {
  auto st = db_.prepare("SELECT count(*) FROM jobs WHERE status = ?1");
  st.bind_all(to_string(s));
  return st.step() ? st.integer(0) : 0;
}

long long JobStore::count_of(const Owner& owner, JobStatus s) {
  auto st = db_.prepare("SELECT count(*) FROM jobs WHERE owner IS ?1 AND status = ?2");
  st.bind_all(owner, to_string(s));
  return st.step() ? st.integer(0) : 0;
}

long long JobStore::count_unfinished(const std::string& owner) {
  auto st = db_.prepare("SELECT count(*) FROM jobs WHERE owner = ?1 AND status IN ('queued', 'running')");
  st.bind_all(owner);
  return st.step() ? st.integer(0) : 0;
}

std::optional<Owner> JobStore::job_owner(long long id) { return owner_in(db_, "SELECT owner FROM jobs WHERE id = ?1", id); }

std::optional<Owner> JobStore::sweep_owner(long long id) {
  return owner_in(db_, "SELECT owner FROM sweeps WHERE id = ?1", id);
}

std::vector<JobEvent> JobStore::events(long long id) {
  auto st = db_.prepare("SELECT at, event, detail FROM events WHERE job_id = ?1 ORDER BY id");
  st.bind_all(id);
  std::vector<JobEvent> out;
  while (st.step()) out.push_back({st.real(0), st.text(1), st.text(2)});
  return out;
}

void JobStore::add_event(long long id, const std::string& event, const std::string& detail) {
  insert_event(db_, id, unix_now(), event, detail);
}

std::optional<JobRecord> JobStore::claim_next_if(const std::string& detail,
                                                 const std::function<bool(const JobRecord&)>& admit,
                                                 const ClaimRules& rules) {
  const double now = unix_now();
  Transaction tx(db_);
  // Per owner (NULL, the anonymous user, is one owner: IS compares it): jobs running now, and when
  // its last job started. ?1: the most one owner may run while others wait (0: no limit).
  auto next = db_.prepare(std::string("WITH running AS (SELECT owner, count(*) AS n FROM jobs WHERE status = 'running' "
                                      "GROUP BY owner), "
                                      "served AS (SELECT owner, max(started_at) AS at FROM jobs WHERE started_at IS NOT "
                                      "NULL GROUP BY owner) "
                                      "SELECT ") +
                          job_columns_of("j") +
                          " FROM jobs j LEFT JOIN running r ON r.owner IS j.owner LEFT JOIN served s ON s.owner IS "
                          "j.owner WHERE j.status = 'queued' AND (?2 IS NULL OR j.sweep_id = ?2) AND (?1 <= 0 OR "
                          "coalesce(r.n, 0) < ?1 OR NOT EXISTS (SELECT 1 FROM jobs o LEFT JOIN running ro ON ro.owner "
                          "IS o.owner WHERE o.status = 'queued' AND o.owner IS NOT j.owner AND coalesce(ro.n, 0) < ?1)) "
                          "ORDER BY j.priority DESC, coalesce(r.n, 0), coalesce(s.at, 0), j.id LIMIT 1");
  next.bind_all(rules.max_running_per_owner, rules.sweep);
  if (!next.step()) return std::nullopt;
  JobRecord job = read_job(next);
  if (!admit(job)) return std::nullopt;  // rolls back: nothing changed
  auto st = db_.prepare("UPDATE jobs SET status = 'running', started_at = ?2, finished_at = NULL, "
                        "attempts = attempts + 1 WHERE id = ?1 AND status = 'queued'");
  st.bind_all(job.id, now).run();
  job.status = JobStatus::running;
  job.started_at = now;
  job.finished_at.reset();
  ++job.attempts;
  insert_event(db_, job.id, now, "started", detail + ", attempt " + std::to_string(job.attempts));
  tx.commit();
  return job;
}

std::optional<JobRecord> JobStore::claim_next(const std::string& detail, const ClaimRules& rules) {
  return claim_next_if(detail, [](const JobRecord&) { return true; }, rules);
}

void JobStore::write_outputs(long long id, const OutputBatch& batch, const std::string& progress) {
  Transaction tx(db_);
  insert_outputs(db_, id, batch);
  add_stored_bytes(db_, id, stored_bytes_of(batch));
  db_.prepare("UPDATE jobs SET progress = ?2 WHERE id = ?1").bind_all(id, progress).run();
  tx.commit();
}

void JobStore::finish(long long id, JobStatus status, const OutputBatch& last, const std::string& progress,
                      const std::optional<std::string>& error, const std::string& result) {
  const double now = unix_now();
  Transaction tx(db_);
  insert_outputs(db_, id, last);
  db_.prepare(
         "UPDATE jobs SET status = ?2, finished_at = ?3, progress = ?4, error = ?5, result = ?6 WHERE id = ?1")
      .bind_all(id, to_string(status), now, progress, error, result)
      .run();
  write_summary(db_, id);
  insert_event(db_, id, now, to_string(status), error.value_or(""));
  delete_checkpoint(db_, id);
  recount_stored_bytes(db_, id);
  tx.commit();
}

void JobStore::write_checkpoint(long long id, const OutputBatch& batch, const std::string& progress,
                                const CheckpointRecord& c) {
  Transaction tx(db_);
  insert_outputs(db_, id, batch);
  db_.prepare("UPDATE jobs SET progress = ?2 WHERE id = ?1").bind_all(id, progress).run();
  // The checkpoint replaces the last one: its size counts instead of that one's.
  auto before = db_.prepare("SELECT coalesce(length(state) + length(snapshots), 0) FROM checkpoints WHERE job_id = ?1");
  before.bind_all(id);
  const long long replaced = before.step() ? before.integer(0) : 0;
  upsert_checkpoint(db_, id, c);
  add_stored_bytes(db_, id, stored_bytes_of(batch) + (long long)(c.state.size() + c.snapshots.size()) - replaced);
  tx.commit();
}

std::optional<CheckpointRecord> JobStore::checkpoint(long long id, bool with_state) {
  return read_checkpoint(db_, id, with_state);
}

void JobStore::discard_checkpoint(long long id, const std::string& why) {
  const double now = unix_now();
  Transaction tx(db_);
  delete_checkpoint(db_, id);
  delete_outputs(db_, id);
  recount_stored_bytes(db_, id);
  insert_event(db_, id, now, "checkpoint discarded", why + "; the job runs from t = 0");
  tx.commit();
}

void JobStore::set_snapshot_bytes(long long id, long long bytes) { server::set_snapshot_bytes(db_, id, bytes); }

void JobStore::requeue(long long id, const std::string& event) {
  const double now = unix_now();
  Transaction tx(db_);
  requeue_in(db_, id, now, event);
  tx.commit();
}

bool JobStore::cancel_queued(long long id, const std::string& error, const std::string& result) {
  const double now = unix_now();
  Transaction tx(db_);
  db_.prepare(
         "UPDATE jobs SET status = 'cancelled', finished_at = ?2, error = ?3, result = ?4 "
         "WHERE id = ?1 AND status = 'queued'")
      .bind_all(id, now, error, result)
      .run();
  if (db_.changes() == 0) return false;
  write_summary(db_, id);
  recount_stored_bytes(db_, id);
  insert_event(db_, id, now, "cancelled", "before it started");
  tx.commit();
  return true;
}

bool JobStore::cancel_abandoned(long long id, const std::string& error, const std::string& result) {
  const double now = unix_now();
  Transaction tx(db_);
  db_.prepare(
         "UPDATE jobs SET status = 'cancelled', finished_at = ?2, error = ?3, result = ?4 "
         "WHERE id = ?1 AND status = 'running'")
      .bind_all(id, now, error, result)
      .run();
  if (db_.changes() == 0) return false;
  write_summary(db_, id);
  delete_checkpoint(db_, id);
  recount_stored_bytes(db_, id);
  insert_event(db_, id, now, "cancelled", "it was left running by a store failure; nothing ran it");
  tx.commit();
  return true;
}

JobStore::RemoveOutcome JobStore::remove(long long id) {
  Transaction tx(db_);
  std::optional<long long> sweep_id;
  {
    auto st = db_.prepare("SELECT status, sweep_id FROM jobs WHERE id = ?1");
    st.bind_all(id);
    if (!st.step()) return RemoveOutcome::absent;
    // Its worker is still writing outputs: deleting the row now would fail them half-way.
    if (st.text(0) == to_string(JobStatus::running)) return RemoveOutcome::running;
    if (!st.is_null(1)) sweep_id = st.integer(1);
  }
  // Samples, histograms, profiles and events go with the row: their foreign keys cascade.
  db_.prepare("DELETE FROM jobs WHERE id = ?1").bind_all(id).run();
  if (sweep_id) {
    db_.prepare("DELETE FROM sweeps WHERE id = ?1 AND NOT EXISTS (SELECT 1 FROM jobs WHERE sweep_id = ?1)")
        .bind_all(*sweep_id)
        .run();
    // The sweep's table counted this child.
    db_.prepare("UPDATE sweeps SET finished_table = NULL WHERE id = ?1").bind_all(*sweep_id).run();
  }
  tx.commit();
  return RemoveOutcome::removed;
}

std::optional<std::string> JobStore::finished_table(long long sweep_id) {
  auto st = db_.prepare("SELECT finished_table FROM sweeps WHERE id = ?1");
  st.bind_all(sweep_id);
  if (!st.step()) return std::nullopt;
  return st.optional_text(0);
}

void JobStore::keep_finished_table(long long sweep_id, long long children, const std::string& table) {
  // Only if the sweep still has exactly the children the table counts, all finished (a child
  // deleted meanwhile would make it wrong).
  db_.prepare("UPDATE sweeps SET finished_table = ?3 WHERE id = ?1 AND (SELECT count(*) FROM jobs WHERE sweep_id = ?1) "
              "= ?2 AND NOT EXISTS (SELECT 1 FROM jobs WHERE sweep_id = ?1 AND status IN ('queued', 'running'))")
      .bind_all(sweep_id, children, table)
      .run();
}

std::optional<std::string> JobStore::result_with(long long id, const std::string& pointer, const std::string& value) {
  auto st = db_.prepare("SELECT json_set(result, ?2, json(?3)) FROM jobs WHERE id = ?1 AND json_valid(result)");
  st.bind_all(id, pointer, value);
  if (!st.step()) return std::nullopt;
  return st.optional_text(0);
}

std::vector<long long> JobStore::finished_before(double cutoff) {
  auto st = db_.prepare(
      "SELECT id FROM jobs WHERE status IN ('succeeded', 'failed', 'cancelled') AND finished_at < ?1 "
      "ORDER BY finished_at, id");
  st.bind_all(cutoff);
  std::vector<long long> ids;
  while (st.step()) ids.push_back(st.integer(0));
  return ids;
}

}  // namespace ghostflow::server
