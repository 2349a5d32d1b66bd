// A checkpoint and the outputs produced before it are stored together; a requeue keeps exactly
// those and drops what came after, so a resumed job's seq stays contiguous; a finished job keeps
// no checkpoint; a discarded one takes every output with it.
#include "migrated_store.hpp"
#include "store/job_store.hpp"
#include "store/output_tables.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {

OutputBatch samples(long long first, long long count) {
  OutputBatch b;
  for (long long s = first; s < first + count; ++s) b.samples.push_back({s, 0.01 * double(s), "{\"taylor_D\": 0.1}"});
  return b;
}

CheckpointRecord checkpoint_at(long long step, long long next_sample_seq) {
  // Bytes with NULs in them: the state is a BLOB, not text.
  return CheckpointRecord{.step = step, .t = 0.002 * double(step), .sample_seq = next_sample_seq,
                          .snapshots = "[[0.1, \"a.vtk\"]]", .state = std::string("st\0ate", 6), .written_at = 1.0};
}

}  // namespace

TEST_CASE("a requeued job keeps the outputs of its checkpoint and drops those after it", "[store]") {
  MigratedStore db;
  JobStore store(db.path);
  const long long id = store.submit({"job", 0, "{}", "{}"});
  REQUIRE(store.claim_next("test"));

  store.write_checkpoint(id, samples(0, 10), "{}", checkpoint_at(50, 10));
  store.write_outputs(id, samples(10, 5), "{}");  // after the checkpoint: lost to the crash
  const auto c = store.checkpoint(id);
  REQUIRE(c);
  CHECK(c->state == std::string("st\0ate", 6));
  CHECK(c->step == 50);
  CHECK(c->snapshots == "[[0.1, \"a.vtk\"]]");
  CHECK(store.checkpoint(id, false)->state.empty());

  store.requeue(id, "requeued after restart");
  const auto rows = read_samples(store.db(), id);
  REQUIRE(rows.size() == 10);
  CHECK(rows.back().seq == 9);
  CHECK(store.find(id)->status == JobStatus::queued);
  REQUIRE(store.checkpoint(id));  // what the next claim resumes from

  // A later checkpoint replaces the first: one row per job.
  REQUIRE(store.claim_next("test"));
  store.write_checkpoint(id, samples(10, 10), "{}", checkpoint_at(100, 20));
  CHECK(store.checkpoint(id)->step == 100);
  store.finish(id, JobStatus::succeeded, samples(20, 1), "{}", std::nullopt, "{}");
  CHECK_FALSE(store.checkpoint(id));
  CHECK(read_samples(store.db(), id).size() == 21);
}

TEST_CASE("a job requeued without a checkpoint loses its partial outputs, and a discarded checkpoint takes them too",
          "[store]") {
  MigratedStore db;
  JobStore store(db.path);
  const long long a = store.submit({"a", 0, "{}", "{}"});
  REQUIRE(store.claim_next("test"));
  store.write_outputs(a, samples(0, 5), "{}");
  store.requeue(a, "requeued after restart");
  CHECK(read_samples(store.db(), a).empty());

  REQUIRE(store.claim_next("test"));
  store.write_checkpoint(a, samples(0, 5), "{}", checkpoint_at(10, 5));
  store.discard_checkpoint(a, "checkpoint of another format version");
  CHECK_FALSE(store.checkpoint(a));
  CHECK(read_samples(store.db(), a).empty());
}

TEST_CASE("deleting a job deletes its checkpoint", "[store]") {
  MigratedStore db;
  JobStore store(db.path);
  const long long id = store.submit({"job", 0, "{}", "{}"});
  REQUIRE(store.claim_next("test"));
  store.write_checkpoint(id, samples(0, 2), "{}", checkpoint_at(5, 2));
  store.requeue(id, "interrupted by shutdown");
  REQUIRE(store.remove(id) == JobStore::RemoveOutcome::removed);
  CHECK_FALSE(read_checkpoint(store.db(), id, false));
}

TEST_CASE("a job requeued to resume shows its checkpoint's progress while it waits, never 0", "[store]") {
  MigratedStore db;
  JobStore store(db.path);
  const long long id = store.submit({"job", 0, "{}", "{}"});
  const long long plain = store.submit({"plain", 0, "{}", "{}"});
  REQUIRE(store.claim_next("test"));
  REQUIRE(store.claim_next("test"));
  const std::string running =
      R"({"step": 70, "steps_total": 100, "t": 0.14, "t_end": 0.2, "fraction": 0.7, "wall_s": 3, "steps_per_s": 20,
          "eta_s": 1.5})";
  store.write_checkpoint(id, samples(0, 10), running, checkpoint_at(58, 10));
  store.write_outputs(id, samples(10, 5), running);
  store.write_outputs(plain, samples(0, 5), running);
  store.requeue(id, "requeued after restart");
  store.requeue(plain, "requeued after restart");

  const auto job = store.find(id);
  REQUIRE(job->progress);
  const auto p = nlohmann::json::parse(*job->progress);
  CHECK(p.at("step") == 58);
  CHECK(p.at("t") == Approx(0.116));
  CHECK(p.at("fraction") == Approx(0.58));
  CHECK(p.at("steps_total") == 100);
  CHECK_FALSE(p.contains("steps_per_s"));  // the lost run's rate says nothing of the next one
  CHECK_FALSE(p.contains("eta_s"));
  // Without a checkpoint it starts over: no progress.
  CHECK_FALSE(store.find(plain)->progress);
}
