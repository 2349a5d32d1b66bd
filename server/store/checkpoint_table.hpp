#pragma once
// The checkpoints table (schema/sql/004_checkpoints.sql): a running job's latest resumable state,
// with the next seq of each output table when it was taken, so that the rows stored after it can
// be told apart (and deleted when the job resumes from it). Used inside JobStore's transactions.
#include "store/sqlite_db.hpp"

#include <optional>
#include <string>

namespace ghostflow::server {

struct CheckpointRecord {
  long long step = 0;
  double t = 0;
  long long sample_seq = 0, histogram_seq = 0, profile_seq = 0;  // the next seq of each table
  std::string snapshots = "[]";  // JSON [[t, "file"], ...] of the VTK files written before it
  std::string state;             // the engine's bytes (sim::Checkpoint::state)
  double written_at = 0;
};

void upsert_checkpoint(Database& db, long long job_id, const CheckpointRecord& c);
// `with_state` false reads everything but the (large) state.
std::optional<CheckpointRecord> read_checkpoint(Database& db, long long job_id, bool with_state = true);
void delete_checkpoint(Database& db, long long job_id);
// Deletes the outputs stored after the checkpoint (seq at or past its next seqs).
void delete_outputs_after(Database& db, long long job_id, const CheckpointRecord& c);

}  // namespace ghostflow::server
