// What each job keeps on disk, per owner (store/storage_usage.hpp): kept as outputs and checkpoints
// are written, counted again exactly at the end of a run, and a checkpoint replaced counts once.
#include "migrated_store.hpp"
#include "store/job_store.hpp"
#include "store/storage_usage.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {

OutputBatch samples(long long first, long long count) {
  OutputBatch b;
  for (long long s = first; s < first + count; ++s) b.samples.push_back({s, 0.01 * double(s), std::string(100, '1')});
  return b;
}

long long stored(JobStore& store, long long id) {
  auto st = store.db().prepare("SELECT stored_bytes FROM jobs WHERE id = ?1");
  st.bind_all(id);
  REQUIRE(st.step());
  return st.integer(0);
}

CheckpointRecord checkpoint(long long step, std::size_t bytes) {
  return CheckpointRecord{.step = step, .t = 0.1, .sample_seq = 0, .snapshots = "[]", .state = std::string(bytes, 's')};
}

}  // namespace

TEST_CASE("a job's stored bytes grow with its outputs and checkpoints and are counted again at its end", "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long id = store.submit({"job", 0, "{}", "{}"}, "alice");
  const long long other = store.submit({"job", 0, "{}", "{}"}, "bob");
  REQUIRE(store.claim_next("test"));
  const long long at_submit = stored(store, id);
  CHECK(at_submit == 0);

  store.write_outputs(id, samples(0, 100), "{}");
  const long long with_samples = stored(store, id);
  CHECK(with_samples >= 100 * 100);
  store.write_checkpoint(id, {}, "{}", checkpoint(10, 50000));
  CHECK(stored(store, id) >= with_samples + 50000);
  // The next checkpoint replaces the last: its size counts instead, not beside it.
  store.write_checkpoint(id, {}, "{}", checkpoint(20, 20000));
  const long long replaced = stored(store, id);
  CHECK(replaced < with_samples + 50000);
  CHECK(replaced >= with_samples + 20000);

  store.finish(id, JobStatus::succeeded, samples(100, 10), "{}", std::nullopt, std::string(3000, 'r'));
  const long long finished = stored(store, id);
  CHECK(finished >= 110 * 100 + 3000);
  CHECK(finished < replaced);  // the checkpoint went with the finish

  store.set_snapshot_bytes(id, 7000);
  const StorageUsage alice = storage_usage_of(store.db(), "alice");
  CHECK(alice.stored_bytes == finished);
  CHECK(alice.snapshot_bytes == 7000);
  CHECK(alice.total() == finished + 7000);
  CHECK(alice.jobs == 1);
  CHECK(storage_usage_of(store.db(), "bob").total() == stored(store, other));
  CHECK(storage_usage_of(store.db(), "carol").jobs == 0);
  // A deleted job takes its bytes with it.
  CHECK(store.remove(id) == JobStore::RemoveOutcome::removed);
  CHECK(storage_usage_of(store.db(), "alice").total() == 0);
}
