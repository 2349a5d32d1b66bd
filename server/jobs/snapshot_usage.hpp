#pragma once
// The disk that jobs' VTK snapshots take (<data>/snapshots/<id>/), counted from the files as they
// are (links not followed) into each job's snapshot_bytes (store/storage_usage.hpp): at every
// start of the daemon, and when a job ends.
#include "store/job_store.hpp"

#include <filesystem>

namespace ghostflow::server {

long long snapshot_folder_bytes(const std::filesystem::path& snapshots_root, long long id);
// Every job's snapshot_bytes from disk; returns the total.
long long recount_snapshot_usage(JobStore& store, const std::filesystem::path& snapshots_root);

}  // namespace ghostflow::server
