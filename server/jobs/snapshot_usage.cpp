#include "jobs/snapshot_usage.hpp"

#include "files/snapshot_listing.hpp"
#include "files/no_follow.hpp"

#include <charconv>
#include <map>

namespace ghostflow::server {

namespace {

long long bytes_in(const FileDescriptor& folder) {
  long long bytes = 0;
  for (const auto& f : regular_files_in(folder)) bytes += (long long)f.bytes;
  return bytes;
}

}  // namespace

long long snapshot_folder_bytes(const std::filesystem::path& snapshots_root, long long id) {
  return bytes_in(open_snapshot_folder(snapshots_root, id));
}

long long recount_snapshot_usage(JobStore& store, const std::filesystem::path& snapshots_root) {
  std::map<long long, long long> by_job;
  const FileDescriptor root = open_directory(snapshots_root);
  std::error_code ec;
  for (std::filesystem::directory_iterator it(snapshots_root, ec), end; root && !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    long long id = 0;
    const auto [at, err] = std::from_chars(name.data(), name.data() + name.size(), id);
    if (err != std::errc() || at != name.data() + name.size() || id <= 0) continue;
    by_job[id] = bytes_in(open_directory_in(root, name));  // empty for a link: not followed
  }
  Transaction tx(store.db());
  store.db().exec("UPDATE jobs SET snapshot_bytes = 0 WHERE snapshot_bytes != 0");
  long long total = 0;
  for (const auto& [id, bytes] : by_job) {
    store.set_snapshot_bytes(id, bytes);
    total += bytes;
  }
  tx.commit();
  return total;
}

}  // namespace ghostflow::server
