#pragma once
// What each job keeps on disk (schema/sql/012_storage_usage.sql): its rows in the store, kept up
// to date as they are written and counted again exactly at the ends of its runs, and its snapshot
// files, which the daemon counts. Per owner, they are what --max-stored-per-user bounds.
#include "store/job_record.hpp"
#include "store/sqlite_db.hpp"

#include <optional>
#include <string>

namespace ghostflow::server {

// The bytes a batch of outputs adds to the store (its text, and a row's keys).
long long stored_bytes_of(const OutputBatch& batch);
// A job's stored_bytes += `bytes` (a batch written, a checkpoint replaced).
void add_stored_bytes(Database& db, long long job_id, long long bytes);
// A job's stored_bytes counted again from its rows (at a finish, a requeue, a discard).
void recount_stored_bytes(Database& db, long long job_id);
// A job's snapshot files, as counted on disk.
void set_snapshot_bytes(Database& db, long long job_id, long long bytes);

struct StorageUsage {
  long long stored_bytes = 0;    // rows in the store
  long long snapshot_bytes = 0;  // VTK files
  long long jobs = 0;            // every job, finished ones included
  long long total() const { return stored_bytes + snapshot_bytes; }
};
// Everything one owner keeps (nullopt: the anonymous user of a daemon without tokens).
StorageUsage storage_usage_of(Database& db, const std::optional<std::string>& owner);

}  // namespace ghostflow::server
