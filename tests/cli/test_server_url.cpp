// client-cli/server_url: which daemon a command talks to, and the request targets it builds.
#include "server_url.hpp"

#include <catch2/catch.hpp>

using ghostflow::cli::parse_server_url;
using ghostflow::cli::UrlError;

TEST_CASE("a server URL gives host, port and path prefix", "[cli][url]") {
  const auto u = parse_server_url("http://127.0.0.1:8787");
  CHECK(u.host == "127.0.0.1");
  CHECK(u.port == "8787");
  CHECK(u.prefix == "");
  CHECK(u.target("/v1/jobs") == "/v1/jobs");

  const auto proxied = parse_server_url("http://lab.example:8080/ghostflow/");
  CHECK(proxied.host == "lab.example");
  CHECK(proxied.prefix == "/ghostflow");  // trailing slash dropped: no "//v1"
  CHECK(proxied.target("/v1/health") == "/ghostflow/v1/health");

  CHECK(parse_server_url("http://localhost").port == "80");
  CHECK(parse_server_url("http://[::1]:9000").host == "::1");  // the resolver wants no brackets
}

TEST_CASE("a bare host:port is taken as http", "[cli][url]") {
  const auto u = parse_server_url("127.0.0.1:8787");
  CHECK(u.host == "127.0.0.1");
  CHECK(u.port == "8787");
  CHECK(u.text == "127.0.0.1:8787");  // messages show what the user wrote
}

TEST_CASE("URLs the client cannot use are refused with a reason", "[cli][url]") {
  CHECK_THROWS_AS(parse_server_url("https://lab.example"), UrlError);  // no TLS in the client
  CHECK_THROWS_WITH(parse_server_url("ftp://lab.example"), Catch::Contains("only http://"));
  CHECK_THROWS_AS(parse_server_url("http://"), UrlError);
  CHECK_THROWS_AS(parse_server_url("http://host:99999"), UrlError);
  CHECK_THROWS_AS(parse_server_url("http://host:8787/?x=1"), UrlError);
  CHECK_THROWS_AS(parse_server_url("http://a b"), UrlError);
}

TEST_CASE("query parameters are percent-encoded into the target", "[cli][url]") {
  const auto u = parse_server_url("http://127.0.0.1:8787");
  CHECK(u.target("/v1/jobs", {{"status", "running"}, {"limit", "5"}}) == "/v1/jobs?status=running&limit=5");
  const auto t = u.target("/v1/jobs/7/series", {{"fields", "taylor_D,area_ratio"}, {"format", "a b&c"}});
  CHECK_THAT(t, Catch::StartsWith("/v1/jobs/7/series?fields=taylor_D"));
  CHECK_THAT(t, Catch::EndsWith("format=a%20b%26c"));
}

TEST_CASE("unix:/PATH is the daemon's Unix socket, and a relative path is refused", "[cli][url]") {
  const auto s = parse_server_url("unix:/run/ghostflow/ghostflow.sock");
  CHECK(s.socket == "/run/ghostflow/ghostflow.sock");
  CHECK(s.host == "localhost");
  CHECK(s.prefix.empty());
  CHECK(s.target("/v1/jobs") == "/v1/jobs");
  CHECK(parse_server_url("http://127.0.0.1:8787").socket.empty());
  CHECK_THROWS_AS(parse_server_url("unix:run/ghostflow.sock"), UrlError);
  CHECK_THROWS_AS(parse_server_url("unix:"), UrlError);
}
