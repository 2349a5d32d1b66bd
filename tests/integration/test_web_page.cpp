// The web page's files at / and /static/..., compiled into the daemon: their types, validators
// and security headers; and GET /v1/examples, which its form offers.
#include "job_helpers.hpp"
#include "raw_connection.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace ghostflow::test;
using json = nlohmann::json;

TEST_CASE("the page is served at / with a strict content security policy", "[integration]") {
  TempDir dir;
  Daemon d(dir.path());
  const auto index = d.get("/");
  REQUIRE(index.status == 200);
  CHECK(index.content_type == "text/html; charset=utf-8");
  CHECK_THAT(index.body, Catch::Contains("static/js/app.js"));
  CHECK_THAT(index.header("Content-Security-Policy"), Catch::Contains("default-src 'self'"));
  CHECK_THAT(index.header("Content-Security-Policy"), Catch::Contains("script-src 'self';"));
  CHECK(index.header("X-Content-Type-Options") == "nosniff");
  CHECK_FALSE(index.header("ETag").empty());

  const auto js = d.get("/static/js/app.js");
  REQUIRE(js.status == 200);
  CHECK(js.content_type == "text/javascript; charset=utf-8");
  const auto uplot = d.get("/static/vendor/uplot/uPlot.iife.min.js");
  REQUIRE(uplot.status == 200);
  CHECK_THAT(uplot.body, Catch::Contains("uPlot"));
  CHECK(d.get("/static/vendor/uplot/uPlot.min.css").content_type == "text/css; charset=utf-8");
  CHECK(d.get("/static/vendor/uplot/LICENSE").status == 200);

  CHECK(d.get("/static/nothing.js").status == 404);
  CHECK(d.get("/static/..%2F..%2Fserver%2Fmain.cpp").status == 404);
  CHECK(d.post("/").status == 405);
}

TEST_CASE("a page file named by its ETag in If-None-Match answers 304 without a body", "[integration]") {
  TempDir dir;
  Daemon d(dir.path());
  const std::string etag = d.get("/static/app.css").header("ETag");
  REQUIRE(etag.size() > 2);
  RawConnection c(d.port());
  c.send("GET /static/app.css HTTP/1.1\r\nHost: 127.0.0.1\r\nIf-None-Match: " + etag + "\r\n\r\n");
  const auto same = c.read_response();
  CHECK(same.status == 304);
  CHECK(same.body.empty());
  c.send("GET /static/app.css HTTP/1.1\r\nHost: 127.0.0.1\r\nIf-None-Match: \"stale\"\r\n\r\n");
  CHECK(c.read_response().status == 200);
  // RFC 9110: a list, weak comparison, and "*" (any current copy) match too.
  for (const std::string& header : std::vector<std::string>{"\"stale\", W/" + etag, "*", " " + etag + " "}) {
    c.send("GET /static/app.css HTTP/1.1\r\nHost: 127.0.0.1\r\nIf-None-Match:" + header + "\r\n\r\n");
    INFO(header);
    CHECK(c.read_response().status == 304);
  }
}

TEST_CASE("the page's own POST passes the origin check: same Origin as Host", "[integration]") {
  TempDir dir;
  Daemon d(dir.path());
  const std::string host = "127.0.0.1:" + std::to_string(d.port());
  const std::string body = tiny_job(0.02).dump();
  RawConnection c(d.port());
  c.send("POST /v1/jobs HTTP/1.1\r\nHost: " + host + "\r\nOrigin: http://" + host +
         "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
  CHECK(c.read_response().status == 201);
}

TEST_CASE("GET /v1/examples lists the example jobs as compiled in", "[integration]") {
  TempDir dir;
  Daemon d(dir.path());
  const auto r = d.get("/v1/examples");
  REQUIRE(r.status == 200);
  const json examples = r.json().at("examples");
  std::ifstream in(std::string(GHOSTFLOW_SOURCE_DIR) + "/schema/examples/quick.json");
  const json quick = json::parse(in);
  bool found_quick = false, found_paper = false, found_sweep = false;
  for (const auto& e : examples) {
    if (e.at("name") == "quick") found_quick = e.at("spec") == quick;
    if (e.at("name").get<std::string>().rfind("paper/", 0) == 0) found_paper = true;
    if (e.at("sweep") == true) found_sweep = true;
  }
  CHECK(found_quick);
  CHECK(found_paper);
  CHECK(found_sweep);
}
