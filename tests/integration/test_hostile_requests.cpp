// Requests that once took the shared daemon down or made it answer 500 with a library's text: each
// is now a 400 or 422 in our error shape, and the daemon goes on serving. Every case ends by asking
// /v1/health, which would fail if the request had crashed the process.
#include "job_helpers.hpp"
#include "raw_connection.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::test;
using json = nlohmann::json;

namespace {

json refusal(const HttpResponse& r, int status, const std::string& code) {
  INFO(r.status << " " << r.body.substr(0, 400));
  REQUIRE(r.status == status);
  REQUIRE(r.content_type == "application/json");
  const json e = r.json().at("error");
  CHECK(e.at("code") == code);
  CHECK(e.at("message").get<std::string>().find("json.exception") == std::string::npos);
  return e;
}

void still_serving(const Daemon& d) {
  const auto health = d.get("/v1/health");
  REQUIRE(health.status == 200);
  CHECK(health.json().at("status") == "ok");
}

}  // namespace

TEST_CASE("a sweep with 450,000 nested arrays is refused while parsing and the daemon survives", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  // The request from the report: under --max-body, deep enough to overflow any recursive copy.
  const std::string deep = std::string(450'000, '[') + std::string(450'000, ']');
  const std::string body = R"({"sweep": {"domain.grid": [16, 32]}, "x": )" + deep + "}";
  REQUIRE(body.size() < 1024 * 1024);
  const json e = refusal(d.post("/v1/jobs", body), 400, "json_too_complex");
  CHECK(e.at("message").get<std::string>().find("levels deep") != std::string::npos);
  still_serving(d);
}

TEST_CASE("1e999, bad UTF-8 and a bad percent-escape are 400s, never 500", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(0.1);
  std::string text = job.dump();
  const std::string dt = "\"dt\":0.002";
  REQUIRE(text.find(dt) != std::string::npos);
  text.replace(text.find(dt), dt.size(), "\"dt\":1e999");
  refusal(d.post("/v1/jobs", text), 400, "malformed_json");
  refusal(d.post("/v1/jobs?dry_run=true", text), 400, "malformed_json");

  const json e = refusal(d.post("/v1/jobs", "{\"name\": \"caf\xE9\"}"), 400, "malformed_json");
  CHECK(e.at("message").get<std::string>().find("UTF-8") != std::string::npos);

  // %FF decodes to a byte that is not UTF-8; the refusal quotes it without failing to encode it.
  const auto r = d.get("/v1/jobs?status=%FF");
  refusal(r, 400, "invalid_parameter");
  refusal(d.get("/v1/jobs?limit=%FF%FE"), 400, "invalid_parameter");
  still_serving(d);
}

TEST_CASE("a sweep is refused at its first invalid child, with at most ~100 errors", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(0.1);
  // 256 children, each carrying thousands of unknown fields: refused at the first child.
  job["sweep"] = {{"time.end", json::array()}};
  for (int i = 0; i < 256; ++i) job["sweep"]["time.end"].push_back(0.1 + 0.001 * i);
  for (int i = 0; i < 20'000; ++i) job[std::string("x").append(std::to_string(i))] = i;  // not "x" + ...: GCC 12 -Wrestrict
  const auto r = d.post("/v1/jobs", job.dump());
  refusal(r, 422, "unknown_field");
  const json errors = r.json().at("errors");
  CHECK(errors.size() <= 101);
  CHECK(errors.back().at("code") == "too_many_errors");
  CHECK(errors[0].at("message").get<std::string>().find("time.end = 0.1") != std::string::npos);
  CHECK(d.get("/v1/sweeps").json().at("total") == 0);
  still_serving(d);
}

TEST_CASE("output bombs are refused at submission, naming the field", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(100.0);
  job["outputs"]["every"] = job["time"]["dt"];  // 50,000 steps, one sample each: under the limit
  CHECK(d.post("/v1/jobs?dry_run=true", job.dump()).status == 200);
  job["time"]["end"] = 1000.0;  // 500,000 samples
  CHECK(refusal(d.post("/v1/jobs", job.dump()), 422, "too_many_samples").at("path") == "/outputs/every");

  job = tiny_job(0.1);
  job["outputs"]["histograms"] = {{"times", json::array()}, {"bin_width", 1e-12}};
  for (int i = 0; i < 500; ++i) job["outputs"]["histograms"]["times"].push_back(0.0002 * i);
  const auto r = d.post("/v1/jobs", job.dump());
  refusal(r, 422, "too_many_items");
  bool bin_width_refused = false;
  const json errors = r.json().at("errors");
  for (const auto& e : errors) bin_width_refused |= e.at("path") == "/outputs/histograms/bin_width";
  CHECK(bin_width_refused);

  job = tiny_job(0.1);
  job["name"] = std::string(5000, 'n');
  refusal(d.post("/v1/jobs", job.dump()), 422, "too_long");
  job["name"] = "../../../etc/passwd";
  refusal(d.post("/v1/jobs", job.dump()), 422, "invalid_name");
  CHECK(d.get("/v1/jobs").json().at("total") == 0);
  still_serving(d);
}

TEST_CASE("headers past 16 KiB are refused with 431 headers_too_large, and the daemon goes on", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  RawConnection c(d.port());
  c.send("GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Padding: " + std::string(20 * 1024, 'a') + "\r\n\r\n");
  const auto r = c.read_response();
  const json e = refusal(r, 431, "headers_too_large");
  CHECK(e.at("message").get<std::string>().find("16384") != std::string::npos);
  CHECK(r.header("Connection") == "close");

  // Half the limit is an ordinary request.
  RawConnection ok(d.port());
  ok.send("GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Padding: " + std::string(8 * 1024, 'a') + "\r\n\r\n");
  CHECK(ok.read_response().status == 200);
  still_serving(d);
}

TEST_CASE("a message that is not valid HTTP/1.1 gets 400 malformed_request before the close", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  for (const std::string head : {"POST /v1/jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: abc\r\n\r\n",
                                 "POST /v1/jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 2\r\n"
                                 "Content-Length: 3\r\n\r\n{}",
                                 "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nBad Header: x\r\n\r\n",
                                 "GET /v1/health HTTP/2.0\r\nHost: 127.0.0.1\r\n\r\n",
                                 "GET /v1/health HTTP/1.1\r\n\r\n",
                                 "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: evil.example\r\n\r\n"}) {
    RawConnection c(d.port());
    c.send(head);
    const auto r = c.read_response();
    INFO(head);
    refusal(r, 400, "malformed_request");
    CHECK(r.header("Connection") == "close");
  }
  still_serving(d);
}

TEST_CASE("HEAD answers as GET would, without the body, and the connection stays in step", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  RawConnection c(d.port());
  c.send("HEAD /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  std::string got;
  while (got.find("\r\n\r\n") == std::string::npos) got += c.read_some(4096);
  INFO(got);
  CHECK(got.rfind("HTTP/1.1 200", 0) == 0);
  const auto at = got.find("Content-Length: ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stol(got.substr(at + 16)) > 20);  // the length of the health body it did not send
  CHECK(got.substr(got.find("\r\n\r\n") + 4).empty());
  c.send_get("/v1/health");
  CHECK(c.read_response().status == 200);
}

TEST_CASE("web pages cannot drive a loopback daemon: a foreign Origin or Host is refused with 403", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string job = tiny_job(0.02, "from-a-page").dump();
  // A cross-site POST from a page the user happens to have open.
  RawConnection page(d.port());
  page.send("POST /v1/jobs HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(d.port()) +
            "\r\nOrigin: http://evil.example\r\nContent-Type: application/json\r\nContent-Length: " +
            std::to_string(job.size()) + "\r\n\r\n" + job);
  refusal(page.read_response(), 403, "forbidden_origin");
  // DNS rebinding: a page whose own name now resolves to 127.0.0.1.
  RawConnection rebound(d.port());
  rebound.send("GET /v1/jobs HTTP/1.1\r\nHost: evil.example:" + std::to_string(d.port()) + "\r\n\r\n");
  refusal(rebound.read_response(), 403, "foreign_host");
  // Nothing was queued, and the CLI's requests (loopback Host, no Origin) are served as before.
  CHECK(d.get("/v1/jobs").json().at("total") == 0);
  still_serving(d);
}
