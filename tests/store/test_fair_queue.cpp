// The queue is fair between owners (JobStore::claim_next): priority first; among equals the owner
// with the fewest jobs running, then the one served longest ago (round-robin), then the oldest
// job; --max-running-per-user holds an owner back only while someone below it waits.
#include "migrated_store.hpp"
#include "store/job_store.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {

long long submit(JobStore& store, const Owner& owner, int priority = 0) {
  return store.submit({owner.value_or("anonymous"), priority, "{}", "{}"}, owner);
}

// Claims the next job, and dates its start `at` (claims within one microsecond would tie).
std::string claim(JobStore& store, double at, const ClaimRules& rules = {}) {
  const auto job = store.claim_next("test", rules);
  if (!job) return "none";
  store.db().prepare("UPDATE jobs SET started_at = ?2 WHERE id = ?1").bind_all(job->id, at).run();
  return job->owner.value_or("anonymous");
}

void finish(JobStore& store, const std::string& owner) {
  auto st = store.db().prepare("SELECT id FROM jobs WHERE status = 'running' AND owner IS ?1 ORDER BY id LIMIT 1");
  st.bind_all(owner == "anonymous" ? Owner() : Owner(owner));
  REQUIRE(st.step());
  store.finish(st.integer(0), JobStatus::succeeded, {}, "{}", std::nullopt, "{}");
}

}  // namespace

TEST_CASE("one worker serves owners in turn, however many jobs each queued first", "[store][queue]") {
  MigratedStore m;
  JobStore store(m.path);
  for (int i = 0; i < 3; ++i) submit(store, "alice");
  for (int i = 0; i < 3; ++i) submit(store, "bob");
  submit(store, std::nullopt);
  std::string order;
  for (int k = 0; k < 7; ++k) {
    const std::string who = claim(store, 100.0 + k);
    order += (order.empty() ? "" : " ") + who;
    finish(store, who);
  }
  // Alice's job is the oldest, then each owner not yet served, then round the owners again.
  CHECK(order == "alice bob anonymous alice bob alice bob");
}

TEST_CASE("among equal priorities the owner with fewer jobs running goes first, and priority still wins", "[store][queue]") {
  MigratedStore m;
  JobStore store(m.path);
  submit(store, "alice");
  submit(store, "alice");
  submit(store, "bob");
  CHECK(claim(store, 1) == "alice");
  CHECK(claim(store, 2) == "bob");    // alice already runs one
  CHECK(claim(store, 3) == "alice");  // bob has none left queued
  submit(store, "bob");
  submit(store, "alice", 5);
  CHECK(claim(store, 4) == "alice");  // the higher priority, though alice runs two and bob one
  CHECK(claim(store, 5) == "bob");
  CHECK(claim(store, 6) == "none");
}

TEST_CASE("an owner at --max-running-per-user waits while someone below it has a job queued", "[store][queue]") {
  MigratedStore m;
  JobStore store(m.path);
  const ClaimRules one{.max_running_per_owner = 1};
  submit(store, "alice", 10);
  submit(store, "alice", 10);
  submit(store, "alice", 10);
  submit(store, "bob");
  CHECK(claim(store, 1, one) == "alice");
  // Alice's priority is higher, but she holds her one worker and bob, below it, waits.
  CHECK(claim(store, 2, one) == "bob");
  // Nobody below the limit waits now: alice may take an idle worker rather than leave it idle.
  CHECK(claim(store, 3, one) == "alice");
  CHECK(claim(store, 4) == "alice");
}

TEST_CASE("a Slurm array's claim takes only its sweep's children, whoever else waits", "[store][queue]") {
  MigratedStore m;
  JobStore store(m.path);
  submit(store, "bob");
  const auto s = store.submit_sweep({"study", "{}", "[]"}, {{{"a", 0, "{}", "{}"}, "{}"}, {{"b", 0, "{}", "{}"}, "{}"}},
                                    "alice");
  const auto first = store.claim_next("test", {.sweep = s.id});
  REQUIRE(first);
  CHECK(first->sweep_id == s.id);
  const auto second = store.claim_next("test", {.sweep = s.id});
  REQUIRE(second);
  CHECK(second->sweep_id == s.id);
  CHECK_FALSE(store.claim_next("test", {.sweep = s.id}));
  CHECK(store.claim_next("test")->owner == "bob");
}
