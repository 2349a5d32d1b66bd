// The owner column of jobs and sweeps (schema 004): submissions record it, a sweep's children take
// the sweep's, lists filter by it, and the per-user quota counts only a user's unfinished jobs.
#include "migrated_store.hpp"
#include "store/job_store.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {

long long submit(JobStore& store, const Owner& owner) { return store.submit({"j", 0, "{}", "{}"}, owner); }

}  // namespace

TEST_CASE("a job keeps its owner, and an anonymous one has none", "[store][owners]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long alice = submit(store, "alice");
  const long long anonymous = submit(store, std::nullopt);
  CHECK(store.find(alice)->owner == "alice");
  CHECK_FALSE(store.find(anonymous)->owner);
  REQUIRE(store.job_owner(alice));
  CHECK(*store.job_owner(alice) == Owner("alice"));
  REQUIRE(store.job_owner(anonymous));  // the job exists ...
  CHECK_FALSE(*store.job_owner(anonymous));  // ... and belongs to no user
  CHECK_FALSE(store.job_owner(anonymous + 1));  // no such job
}

TEST_CASE("a sweep's children belong to the sweep's owner", "[store][owners]") {
  MigratedStore m;
  JobStore store(m.path);
  const auto s = store.submit_sweep({"study", "{}", "[]"}, {{{"a", 0, "{}", "{}"}, "{}"}, {{"b", 0, "{}", "{}"}, "{}"}}, "bob");
  CHECK(store.find_sweep(s.id)->owner == "bob");
  CHECK(*store.sweep_owner(s.id) == Owner("bob"));
  CHECK_FALSE(store.sweep_owner(s.id + 1));
  for (const auto& j : store.sweep_jobs(s.id)) CHECK(j.owner == "bob");
}

TEST_CASE("lists filter by owner, and without a filter show everyone's", "[store][owners]") {
  MigratedStore m;
  JobStore store(m.path);
  submit(store, "alice");
  submit(store, "alice");
  submit(store, "bob");
  submit(store, std::nullopt);
  CHECK(store.list({}, 10, 0).total == 4);
  const auto alices = store.list({}, 10, 0, "alice");
  CHECK(alices.total == 2);
  REQUIRE(alices.jobs.size() == 2);
  for (const auto& j : alices.jobs) CHECK(j.owner == "alice");
  CHECK(store.list({JobStatus::queued}, 1, 0, "alice").jobs.size() == 1);  // status, page and owner together
  CHECK(store.list({JobStatus::running}, 10, 0, "alice").total == 0);
  CHECK(store.list({}, 10, 0, "carol").total == 0);

  store.submit_sweep({"s1", "{}", "[]"}, {}, "alice");
  store.submit_sweep({"s2", "{}", "[]"}, {}, "bob");
  CHECK(store.list_sweeps(10, 0).total == 2);
  const auto bobs = store.list_sweeps(10, 0, "bob");
  REQUIRE(bobs.sweeps.size() == 1);
  CHECK(bobs.sweeps[0].name == "s2");
}

TEST_CASE("a user's unfinished jobs are their queued and running ones", "[store][owners]") {
  MigratedStore m;
  JobStore store(m.path);
  const long long first = submit(store, "alice");
  submit(store, "alice");
  submit(store, "bob");
  CHECK(store.count_unfinished("alice") == 2);
  REQUIRE(store.claim_next("test")->id == first);  // running counts too
  CHECK(store.count_unfinished("alice") == 2);
  store.finish(first, JobStatus::succeeded, {}, "{}", std::nullopt, "{}");
  CHECK(store.count_unfinished("alice") == 1);
  CHECK(store.count_unfinished("bob") == 1);
  CHECK(store.count_unfinished("carol") == 0);
}
