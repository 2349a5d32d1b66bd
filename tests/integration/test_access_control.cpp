// Owners and tokens against a real daemon: without tokens everything works as before; once
// `ghostflowd token create` has made some, every /v1 request but health needs one (401), a job or
// sweep of another user is 404 to everyone but an admin, lists show the caller's own, and the
// per-user quota answers 429 with Retry-After.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

json sweep_of(double end) {
  json job = tiny_job(end, "study");
  job["sweep"] = {{"capsule.membrane.G", {0.02, 0.04}}};
  return job;
}

void check_unknown(const HttpResponse& r, const std::string& code) {
  INFO(r.body);
  CHECK(r.status == 404);
  CHECK(r.json().at("error").at("code") == code);
}

}  // namespace

TEST_CASE("a loopback daemon without tokens serves requests without a header, as before", "[integration][auth]") {
  TempDir dir;
  Daemon d(dir.path());
  const auto health = d.get("/v1/health").json();
  CHECK(health.at("token_required") == false);
  const std::string id = submit(d, tiny_job(0.02));
  CHECK(d.get("/v1/jobs/" + id).status == 200);
  CHECK(d.get("/v1/jobs").json().at("total") == 1);
  CHECK_FALSE(job_status(d, id).contains("owner"));
  // A stale token changes nothing there.
  CHECK(Client{d, "gf_stale"}.get("/v1/jobs").status == 200);
}

namespace {

// A daemon with three token holders (alice, bob, an admin) and one job submitted before any
// token existed: once the tokens are made, the need for one starts with the next request.
struct ThreeUsers {
  TempDir dir;
  Daemon d{dir.path(), {"--workers", "1"}};
  const std::string before = submit(d, tiny_job(0.02, "before"));  // anonymous, before any token
  const Client alice{d, create_token(dir.path(), "alice")};
  const Client bob{d, create_token(dir.path(), "bob")};
  const Client admin{d, create_token(dir.path(), "root", true)};
};

}  // namespace

TEST_CASE_METHOD(ThreeUsers, "with tokens, no token or a bad one gets 401 with WWW-Authenticate, and health stays open",
                 "[integration][auth]") {
  for (const auto& r : {d.get("/v1/jobs"), d.post("/v1/jobs", tiny_job(0.02).dump()), d.get("/v1/jobs/" + before),
                        d.get("/v1/nothing-here")}) {
    INFO(r.body);
    CHECK(r.status == 401);
    CHECK(r.json().at("error").at("code") == "unauthorized");
    CHECK(r.header("WWW-Authenticate").rfind("Bearer", 0) == 0);
  }
  const auto wrong = Client{d, alice.token.substr(0, alice.token.size() - 1) + "x"}.get("/v1/jobs");
  CHECK(wrong.status == 401);
  CHECK(wrong.header("WWW-Authenticate").find("invalid_token") != std::string::npos);
  const auto health = d.get("/v1/health");
  CHECK(health.status == 200);
  CHECK(health.json().at("token_required") == true);
  // The token never reaches the log.
  CHECK(d.log().find(alice.token) == std::string::npos);
}

TEST_CASE_METHOD(ThreeUsers, "with tokens, another user's job is 404 for every endpoint, as a job that does not exist",
                 "[integration][auth]") {
  const std::string id = alice.submit(tiny_job(20, "alices"));  // long enough to be cancellable below
  CHECK(alice.get("/v1/jobs/" + id).json().at("owner") == "alice");
  for (const std::string sub : {"", "/series", "/histograms", "/profiles", "/events", "/result"}) {
    INFO(sub);
    check_unknown(bob.get("/v1/jobs/" + id + sub), "unknown_job");
  }
  check_unknown(bob.post("/v1/jobs/" + id + "/cancel"), "unknown_job");
  check_unknown(bob.del("/v1/jobs/" + id), "unknown_job");
  // The same answer as for an id that was never used: nothing tells that the job exists.
  std::string never_used = bob.get("/v1/jobs/999999").body;
  never_used.replace(never_used.find("999999"), 6, id);
  CHECK(bob.get("/v1/jobs/" + id).body == never_used);
  // Bob's attempts changed nothing; alice and the admin still see it.
  CHECK(alice.get("/v1/jobs/" + id).json().at("status") != "cancelled");
  const auto seen = admin.get("/v1/jobs/" + id);
  CHECK(seen.status == 200);
  CHECK(seen.json().at("owner") == "alice");
  // Only the owner or an admin cancels it.
  CHECK(admin.post("/v1/jobs/" + id + "/cancel").status / 100 == 2);
}

TEST_CASE_METHOD(ThreeUsers, "with tokens, another user's job and a missing one answer alike, whatever the query string",
                 "[integration][auth]") {
  const std::string id = alice.submit(tiny_job(0.02, "alices"));
  for (const std::string query : {"", "?x=1", "?limit=abc", "?after_seq=-5", "?format=xml"})
    for (const std::string sub : {"", "/series", "/events", "/result", "/snapshots"}) {
      const auto theirs = bob.get("/v1/jobs/" + id + sub + query);
      const auto missing = bob.get("/v1/jobs/999999" + sub + query);
      INFO(sub + query << ": " << theirs.body << " | " << missing.body);
      CHECK(theirs.status == missing.status);
      CHECK(theirs.json().at("error").at("code") == missing.json().at("error").at("code"));
    }
}

TEST_CASE_METHOD(ThreeUsers, "with tokens, lists hold the caller's own jobs, an admin's hold everyone's or one user's with ?owner",
                 "[integration][auth]") {
  alice.submit(tiny_job(0.02, "a1"));
  alice.submit(tiny_job(0.02, "a2"));
  bob.submit(tiny_job(0.02, "b1"));
  const auto mine = alice.get("/v1/jobs").json();
  CHECK(mine.at("total") == 2);
  for (const auto& j : mine.at("jobs")) CHECK(j.at("owner") == "alice");
  CHECK(bob.get("/v1/jobs").json().at("total") == 1);
  CHECK(admin.get("/v1/jobs").json().at("total") == 4);  // the anonymous job too
  CHECK(admin.get("/v1/jobs?owner=alice").json().at("total") == 2);
  const auto other = bob.get("/v1/jobs?owner=alice");
  CHECK(other.status == 400);
  CHECK(other.json().at("error").at("path") == "");
  CHECK(bob.get("/v1/jobs?owner=bob").json().at("total") == 1);
}

TEST_CASE_METHOD(ThreeUsers, "with tokens, a sweep and its children belong to its submitter", "[integration][auth]") {
  const auto r = alice.post("/v1/jobs", sweep_of(0.02).dump());
  INFO(r.body);
  REQUIRE(r.status == 201);
  const std::string sweep = r.json().at("sweep_id");
  const std::string child = r.json().at("jobs").at(0);
  check_unknown(bob.get("/v1/sweeps/" + sweep), "unknown_sweep");
  check_unknown(bob.get("/v1/sweeps/" + sweep + "/table"), "unknown_sweep");
  check_unknown(bob.post("/v1/sweeps/" + sweep + "/cancel"), "unknown_sweep");
  check_unknown(bob.get("/v1/jobs/" + child), "unknown_job");
  CHECK(bob.get("/v1/sweeps").json().at("total") == 0);
  CHECK(alice.get("/v1/sweeps").json().at("total") == 1);
  CHECK(alice.get("/v1/sweeps/" + sweep).json().at("owner") == "alice");
  CHECK(alice.get("/v1/jobs/" + child).json().at("owner") == "alice");
  CHECK(admin.get("/v1/sweeps/" + sweep).status == 200);
}

TEST_CASE("per-user quotas: 429 with Retry-After past the job count, 422 past the priority ceiling",
          "[integration][auth]") {
  TempDir dir;
  // One worker and jobs of a few seconds: the first runs, the rest wait, none ends meanwhile.
  Daemon d(dir.path(), {"--workers", "1", "--max-jobs-per-user", "2", "--max-priority-per-user", "1"});
  const Client alice{d, create_token(dir.path(), "alice")};
  const Client bob{d, create_token(dir.path(), "bob")};
  const Client admin{d, create_token(dir.path(), "root", true)};
  const json longish = tiny_job(20);

  std::vector<std::string> started = {alice.submit(longish), alice.submit(longish)};
  const auto over = alice.post("/v1/jobs", longish.dump());
  INFO(over.body);
  CHECK(over.status == 429);
  CHECK(over.json().at("error").at("code") == "quota_exceeded");
  CHECK(over.header("Retry-After") == "30");
  // A sweep counts its children: two would pass bob's quota of two once he has one job.
  started.push_back(bob.submit(longish));
  const auto sweep = bob.post("/v1/jobs", sweep_of(20).dump());
  CHECK(sweep.status == 429);
  CHECK(bob.get("/v1/jobs").json().at("total") == 1);  // nothing of the sweep was stored
  // An admin has no per-user quota.
  started.push_back(admin.submit(longish));
  started.push_back(admin.submit(longish));
  started.push_back(admin.submit(longish));

  // The priority ceiling: refused as a limit (the job must ask for less), also in a dry run.
  const auto high = alice.post("/v1/jobs?dry_run=true&priority=5", longish.dump());
  INFO(high.body);
  CHECK(high.status == 422);
  CHECK(high.json().at("error").at("code") == "limit_exceeded");
  CHECK(high.json().at("error").at("path") == "/priority");
  CHECK(alice.post("/v1/jobs?dry_run=true&priority=1", longish.dump()).status == 200);
  CHECK(admin.post("/v1/jobs?dry_run=true&priority=5", longish.dump()).status == 200);
  // Nor can a sweep vary the priority past the ceiling (or at all: it is the queue's, one per sweep).
  json varied = sweep_of(20);
  varied["sweep"]["priority"] = {0, 1000};
  const auto sneaky = alice.post("/v1/jobs?dry_run=true", varied.dump());
  INFO(sneaky.body);
  CHECK(sneaky.status == 422);
  CHECK(sneaky.json().at("error").at("path") == "/sweep/priority");

  // Cancelling one of hers frees a slot.
  REQUIRE(alice.post("/v1/jobs/" + started[1] + "/cancel").status / 100 == 2);
  CHECK(wait_until([&] { return alice.get("/v1/jobs/" + started[1]).json().at("status") == "cancelled"; }, 30s));
  started.push_back(alice.submit(longish));
  for (const auto& id : started) admin.post("/v1/jobs/" + id + "/cancel");
}

TEST_CASE("revoking every token locks the API (401 to everyone), also after a restart", "[integration][auth]") {
  TempDir dir;
  std::string id;
  {
    Daemon d(dir.path());
    id = submit(d, tiny_job(0.02, "before"));  // anonymous, before any token
    const Client alice{d, create_token(dir.path(), "alice")};
    const Client bob{d, create_token(dir.path(), "bob")};
    CHECK(alice.get("/v1/jobs").status == 200);
    REQUIRE(revoke_user(dir.path(), "alice") == 0);
    REQUIRE(revoke_user(dir.path(), "bob") == 0);
    // No token is left, and nothing opened: the anonymous DELETE the issue saw answer 200 is 401.
    for (const auto& r : {d.del("/v1/jobs/" + id), d.get("/v1/jobs"), d.post("/v1/jobs", tiny_job(0.02).dump()),
                          alice.get("/v1/jobs")}) {
      INFO(r.body);
      CHECK(r.status == 401);
    }
    const auto health = d.get("/v1/health").json();
    CHECK(health.at("auth") == "on");
    CHECK(health.at("auth_mode") == "tokens-if-any");
    CHECK(health.at("token_required") == true);
  }
  Daemon again(dir.path());
  CHECK(again.get("/v1/jobs/" + id).status == 401);
  CHECK(again.log().find("auth.locked") != std::string::npos);
}

TEST_CASE("with --auth required a loopback daemon asks for tokens before any exists, and with --auth off runs open and says so",
          "[integration][auth]") {
  TempDir dir;
  {
    Daemon d(dir.path(), {"--auth", "required"});
    CHECK(d.get("/v1/jobs").status == 401);
    CHECK(d.get("/v1/health").json().at("auth") == "on");
  }
  create_token(dir.path(), "alice");
  Daemon open(dir.path(), {"--auth", "off"});
  const auto health = open.get("/v1/health").json();
  CHECK(health.at("auth") == "off");
  CHECK(health.at("auth_mode") == "off");
  CHECK(open.get("/v1/jobs").status == 200);
  const std::string log = open.log();
  CHECK(log.find("warn") != std::string::npos);
  CHECK(log.find("auth.off") != std::string::npos);
}

TEST_CASE("a fresh loopback daemon runs open, and its log and health say so", "[integration][auth]") {
  TempDir dir;
  Daemon d(dir.path());
  CHECK(d.get("/v1/health").json().at("auth") == "off");
  CHECK(d.log().find("auth.open") != std::string::npos);
}
