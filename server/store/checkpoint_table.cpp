#include "store/checkpoint_table.hpp"

namespace ghostflow::server {

void upsert_checkpoint(Database& db, long long job_id, const CheckpointRecord& c) {
  db.prepare(
        "INSERT INTO checkpoints (job_id, step, t, sample_seq, histogram_seq, profile_seq, snapshots, state, written_at) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) ON CONFLICT (job_id) DO UPDATE SET step = ?2, t = ?3, "
        "sample_seq = ?4, histogram_seq = ?5, profile_seq = ?6, snapshots = ?7, state = ?8, written_at = ?9")
      .bind_all(job_id, c.step, c.t, c.sample_seq, c.histogram_seq, c.profile_seq, c.snapshots, Blob{c.state},
                c.written_at)
      .run();
}

std::optional<CheckpointRecord> read_checkpoint(Database& db, long long job_id, bool with_state) {
  auto st = db.prepare(std::string("SELECT step, t, sample_seq, histogram_seq, profile_seq, snapshots, written_at") +
                       (with_state ? ", state" : "") + " FROM checkpoints WHERE job_id = ?1");
  st.bind_all(job_id);
  if (!st.step()) return std::nullopt;
  CheckpointRecord c;
  c.step = st.integer(0);
  c.t = st.real(1);
  c.sample_seq = st.integer(2);
  c.histogram_seq = st.integer(3);
  c.profile_seq = st.integer(4);
  c.snapshots = st.text(5);
  c.written_at = st.real(6);
  if (with_state) c.state = st.blob(7);
  return c;
}

void delete_checkpoint(Database& db, long long job_id) {
  db.prepare("DELETE FROM checkpoints WHERE job_id = ?1").bind_all(job_id).run();
}

void delete_outputs_after(Database& db, long long job_id, const CheckpointRecord& c) {
  db.prepare("DELETE FROM samples WHERE job_id = ?1 AND seq >= ?2").bind_all(job_id, c.sample_seq).run();
  db.prepare("DELETE FROM histograms WHERE job_id = ?1 AND seq >= ?2").bind_all(job_id, c.histogram_seq).run();
  db.prepare("DELETE FROM profiles WHERE job_id = ?1 AND seq >= ?2").bind_all(job_id, c.profile_seq).run();
}

}  // namespace ghostflow::server
