// Every refusal of the API has the documented status and shape {"error": {code, message, path}},
// and a refusal for a limit names the limit and the value given.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

// Checks the status and the error shape; returns the error object.
json refusal(const HttpResponse& r, int status, const std::string& code) {
  INFO(r.status << " " << r.body);
  REQUIRE(r.status == status);
  REQUIRE(r.content_type == "application/json");
  const json e = r.json().at("error");
  CHECK(e.at("code") == code);
  CHECK_FALSE(e.at("message").get<std::string>().empty());
  CHECK(e.contains("path"));
  return e;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("malformed JSON is 400, an invalid spec is 422 with the path of every error", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});

  refusal(d.post("/v1/jobs", "{\"name\": "), 400, "malformed_json");

  json job = tiny_job(0.2);
  job["capsule"]["membrane"]["G"] = -1;
  job["domain"]["grid"] = 15;
  const auto r = d.post("/v1/jobs", job.dump());
  const json e = refusal(r, 422, "out_of_range");
  CHECK(e.at("path") == "/capsule/membrane/G");
  const json all = r.json().at("errors");
  REQUIRE(all.size() == 2);
  CHECK(all[1].at("path") == "/domain/grid");

  job = tiny_job(0.2);
  job["priority"] = "high";
  CHECK(refusal(d.post("/v1/jobs", job.dump()), 422, "wrong_type").at("path") == "/priority");
  refusal(d.post("/v1/jobs?priority=abc", tiny_job(0.2).dump()), 400, "invalid_parameter");

  // A key given twice would run on whichever the parser kept: refused, naming key and object.
  std::string doubled = tiny_job(0.2).dump();
  doubled.insert(doubled.find("\"grid\""), "\"grid\": 9999, ");
  const json twice = refusal(d.post("/v1/jobs", doubled), 400, "malformed_json");
  CHECK_THAT(twice.at("message").get<std::string>(), Catch::Contains("\"grid\" twice") && Catch::Contains("/domain"));

  CHECK(d.get("/v1/jobs").json().at("total") == 0);  // nothing refused was queued
}

TEST_CASE("server limits refuse a job with 422 naming the limit, the option and the value", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--max-grid", "32", "--max-mesh-n", "10", "--max-steps", "1000"});

  json job = tiny_job(0.2);
  job["domain"]["grid"] = 64;
  json e = refusal(d.post("/v1/jobs", job.dump()), 422, "limit_exceeded");
  CHECK(e.at("path") == "/domain/grid");
  CHECK(contains(e.at("message"), "64"));
  CHECK(contains(e.at("message"), "32"));
  CHECK(contains(e.at("message"), "--max-grid"));

  job = tiny_job(0.2);
  job["capsule"]["mesh"]["n"] = 12;
  e = refusal(d.post("/v1/jobs", job.dump()), 422, "limit_exceeded");
  CHECK(e.at("path") == "/capsule/mesh/n");
  CHECK(contains(e.at("message"), "12"));
  CHECK(contains(e.at("message"), "10"));

  e = refusal(d.post("/v1/jobs", tiny_job(4.0).dump()), 422, "limit_exceeded");  // 2000 steps
  CHECK(e.at("path") == "/time/dt");
  CHECK(contains(e.at("message"), "2000"));
  CHECK(contains(e.at("message"), "1000"));
}

TEST_CASE("a body over --max-body is refused with 413 before it reaches the spec layer", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  // The default limit is 1 MiB: one byte more is too much, whatever the content.
  const std::string big(1024 * 1024 + 1, ' ');
  const json e = refusal(d.post("/v1/jobs", big), 413, "body_too_large");
  CHECK(contains(e.at("message"), "1048576"));
  // The daemon is still serving.
  CHECK(d.get("/v1/health").status == 200);
}

TEST_CASE("unknown jobs and endpoints are 404, a wrong method is 405", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  refusal(d.get("/v1/jobs/12345"), 404, "unknown_job");
  refusal(d.get("/v1/jobs/12345/result"), 404, "unknown_job");
  refusal(d.get("/v1/jobs/12345/series"), 404, "unknown_job");
  refusal(d.post("/v1/jobs/12345/cancel"), 404, "unknown_job");
  refusal(d.get("/v1/jobs/not-a-number"), 404, "unknown_job");
  refusal(d.get("/v2/jobs"), 404, "not_found");
  const auto r = http_request(d.port(), "DELETE", "/v1/jobs");
  refusal(r, 405, "method_not_allowed");
  CHECK(contains(r.header("Allow"), "POST"));
}

TEST_CASE("a result before the end and a cancel after it are 409", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string running = submit(d, tiny_job(100.0, "long"));
  REQUIRE(wait_until_running(d, running, 1, 20s));
  const json e = refusal(d.get("/v1/jobs/" + running + "/result"), 409, "wrong_state");
  CHECK(contains(e.at("message"), "running"));

  REQUIRE(d.post("/v1/jobs/" + running + "/cancel").status == 202);
  REQUIRE(wait_for_status(d, running, "cancelled", 30s));
  refusal(d.post("/v1/jobs/" + running + "/cancel"), 409, "wrong_state");
}

TEST_CASE("a full queue refuses a submission with 503 queue_full naming the limit", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--max-queue", "2"});
  const std::string blocker = submit(d, tiny_job(100.0, "blocker"));
  REQUIRE(wait_until_running(d, blocker, 1, 20s));
  const std::string a = submit(d, tiny_job(0.02, "a"));
  const std::string b = submit(d, tiny_job(0.02, "b"));
  const auto r = d.post("/v1/jobs", tiny_job(0.02, "c").dump());
  const json e = refusal(r, 503, "queue_full");
  CHECK(contains(e.at("message"), "--max-queue 2"));
  CHECK_FALSE(r.header("Retry-After").empty());

  // Cancelling a queued job takes it out of the queue at once, and makes room.
  const auto c = d.post("/v1/jobs/" + a + "/cancel");
  REQUIRE(c.status == 200);
  CHECK(c.json().at("status") == "cancelled");
  CHECK(d.get("/v1/jobs/" + a + "/result").json().at("status") == "cancelled");
  submit(d, tiny_job(0.02, "c"));

  REQUIRE(d.post("/v1/jobs/" + blocker + "/cancel").status == 202);
  REQUIRE(wait_for_status(d, b, "succeeded", 30s));
}
