#include "store/storage_usage.hpp"

namespace ghostflow::server {

namespace {

// A row's keys and columns besides its text (job_id, seq, t, ...), roughly.
constexpr long long row_overhead = 24;

}  // namespace

long long stored_bytes_of(const OutputBatch& batch) {
  long long bytes = 0;
  for (const auto& s : batch.samples) bytes += (long long)s.values_json.size() + row_overhead;
  for (const auto& h : batch.histograms) bytes += (long long)(h.centres.size() + h.weights.size()) + row_overhead + 8;
  for (const auto& p : batch.profiles) bytes += (long long)p.loops.size() + row_overhead;
  return bytes;
}

void add_stored_bytes(Database& db, long long job_id, long long bytes) {
  if (bytes == 0) return;
  db.prepare("UPDATE jobs SET stored_bytes = max(0, stored_bytes + ?2) WHERE id = ?1").bind_all(job_id, bytes).run();
}

void recount_stored_bytes(Database& db, long long job_id) {
  // The same sum as schema/sql/012_storage_usage.sql, for one job.
  db.prepare(
        "UPDATE jobs SET stored_bytes = coalesce(length(spec), 0) + coalesce(length(normalised_spec), 0) + "
        "coalesce(length(result), 0) + coalesce(length(summary), 0) + coalesce(length(progress), 0) + "
        "(SELECT coalesce(sum(length(values_json) + 24), 0) FROM samples WHERE job_id = ?1) + "
        "(SELECT coalesce(sum(length(centres) + length(weights) + 32), 0) FROM histograms WHERE job_id = ?1) + "
        "(SELECT coalesce(sum(length(loops) + 24), 0) FROM profiles WHERE job_id = ?1) + "
        "(SELECT coalesce(sum(length(state) + length(snapshots)), 0) FROM checkpoints WHERE job_id = ?1) "
        "WHERE id = ?1")
      .bind_all(job_id)
      .run();
}

void set_snapshot_bytes(Database& db, long long job_id, long long bytes) {
  db.prepare("UPDATE jobs SET snapshot_bytes = ?2 WHERE id = ?1").bind_all(job_id, bytes).run();
}

StorageUsage storage_usage_of(Database& db, const std::optional<std::string>& owner) {
  auto st = db.prepare(
      "SELECT coalesce(sum(stored_bytes), 0), coalesce(sum(snapshot_bytes), 0), count(*) FROM jobs WHERE owner IS ?1");
  st.bind_all(owner);
  if (!st.step()) return {};
  return {st.integer(0), st.integer(1), st.integer(2)};
}

}  // namespace ghostflow::server
