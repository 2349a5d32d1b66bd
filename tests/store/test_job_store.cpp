// The job store's sweeps: a sweep and its children go in together or not at all, come back in
// order with their settings, and their children live the lives of ordinary jobs.
#include "migrated_store.hpp"
#include "store/job_store.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {

NewChild child(const std::string& name, int grid) {
  return {{name, 0, "{}", "{}"}, "{\"domain.grid\": " + std::to_string(grid) + "}"};
}

}  // namespace

TEST_CASE("a sweep's children are stored in order with their settings and its id", "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long alone = store.submit({"single", 0, "{}", "{}"});
  const auto s = store.submit_sweep({"study", "{\"sweep\": {}}", "[{\"path\": \"domain.grid\", \"values\": [32, 64]}]"},
                                    {child("a", 32), child("b", 64)});
  REQUIRE(s.job_ids.size() == 2);
  CHECK(s.job_ids[0] > alone);
  const auto sweep = store.find_sweep(s.id);
  REQUIRE(sweep);
  CHECK(sweep->name == "study");
  const auto jobs = store.sweep_jobs(s.id);
  REQUIRE(jobs.size() == 2);
  CHECK(jobs[0].name == "a");
  CHECK(jobs[1].sweep_settings == "{\"domain.grid\": 64}");
  CHECK(jobs[1].sweep_id == s.id);
  CHECK_FALSE(store.find(alone)->sweep_id);
  CHECK(store.list_sweeps(10, 0).total == 1);
  CHECK_FALSE(store.find_sweep(s.id + 1));

  // The children are ordinary jobs to the queue: claimed oldest first, cancellable.
  const auto claimed = store.claim_next("test");
  REQUIRE(claimed);
  CHECK(claimed->id == alone);
  CHECK(store.cancel_queued(s.job_ids[1], "{}", "{}"));
  CHECK(store.find(s.job_ids[1])->status == JobStatus::cancelled);
}

TEST_CASE("a sweep that cannot be stored whole is not stored at all", "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  // A trigger stands in for any failure half-way through (disk full, a constraint).
  store.db().exec(
      "CREATE TRIGGER refuse_boom BEFORE INSERT ON jobs WHEN NEW.name = 'boom' "
      "BEGIN SELECT RAISE(ABORT, 'refused'); END");
  CHECK_THROWS(store.submit_sweep({"study", "{}", "[]"}, {child("a", 32), child("boom", 64)}));
  CHECK(store.list_sweeps(10, 0).total == 0);
  CHECK(store.db().scalar("SELECT count(*) FROM jobs") == 0);
  CHECK(store.db().scalar("SELECT count(*) FROM events") == 0);
}

TEST_CASE("claim_next_if claims the queue's head only when admitted, otherwise it stays queued", "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long low = store.submit({"low", 0, "{}", "{}"});
  const long long high = store.submit({"high", 5, "{}", "{}"});
  long long offered = 0;
  const auto refuse = [&](const JobRecord& j) {
    offered = j.id;
    return false;
  };
  CHECK_FALSE(store.claim_next_if("worker 1", refuse));
  CHECK(offered == high);  // the head by priority, not overtaken by the other
  CHECK(store.find(high)->status == JobStatus::queued);
  CHECK(store.find(high)->attempts == 0);
  const auto claimed = store.claim_next_if("worker 1", [](const JobRecord&) { return true; });
  REQUIRE(claimed);
  CHECK(claimed->id == high);
  CHECK(claimed->status == JobStatus::running);
  CHECK(claimed->attempts == 1);
  CHECK(store.find(high)->status == JobStatus::running);
  CHECK(store.claim_next("worker 2")->id == low);
}
