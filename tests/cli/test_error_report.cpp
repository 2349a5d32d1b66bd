// client-cli/api_client and error_report: the daemon's errors reach the user as message and JSON
// path with a non-zero exit status, and a missing daemon as a hint that names the URL.
#include "access_token.hpp"
#include "api_client.hpp"
#include "error_report.hpp"
#include "exit_codes.hpp"
#include "http_client.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <catch2/catch.hpp>

#include <sstream>

using namespace ghostflow::cli;

namespace {

std::string report_of(std::exception_ptr e, int& code) {
  std::ostringstream err;
  code = report_error(e, err);
  return err.str();
}

// A loopback port that nothing listens on: bind one, note it, close it.
std::string closed_port() {
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::acceptor a(ioc, {boost::asio::ip::make_address("127.0.0.1"), 0});
  return std::to_string(a.local_endpoint().port());
}

}  // namespace

TEST_CASE("an invalid-spec answer shows each error's path, message and code", "[cli][errors]") {
  const auto e = api_error_from(422, R"j({"error": {"code": "odd_grid", "message": "must be even (got 17)", "path": "/domain/grid"},
      "errors": [{"code": "odd_grid", "message": "must be even (got 17)", "path": "/domain/grid"},
                 {"code": "out_of_range", "message": "must be >= 8 (got 2)", "path": "/capsule/mesh/n"}]})j");
  REQUIRE(e.details.size() == 2);  // the first error is not repeated
  int code = 0;
  const std::string text = report_of(std::make_exception_ptr(e), code);
  CHECK(code == exit_code::refused);
  CHECK(text ==
        "ghostflow: invalid job (HTTP 422)\n"
        "  /domain/grid: must be even (got 17) [odd_grid]\n"
        "  /capsule/mesh/n: must be >= 8 (got 2) [out_of_range]\n");
}

TEST_CASE("an answer that is not the documented error JSON is still shown", "[cli][errors]") {
  const auto e = api_error_from(502, "<html>\nBad Gateway</html>");
  int code = 0;
  const std::string text = report_of(std::make_exception_ptr(e), code);
  CHECK(code == exit_code::unreachable);
  CHECK_THAT(text, Catch::Contains("HTTP 502"));
  CHECK_THAT(text, Catch::Contains("<html> Bad Gateway</html>"));
  CHECK(api_error_from(404, "").details.front().message == "empty answer");
}

TEST_CASE("a 401 says to set GHOSTFLOW_TOKEN and how a token is made", "[cli][errors]") {
  const auto e = api_error_from(401, R"j({"error": {"code": "unauthorized", "message": "this daemon needs a token", "path": ""}})j");
  int code = 0;
  const std::string text = report_of(std::make_exception_ptr(e), code);
  CHECK(code == exit_code::refused);
  CHECK_THAT(text, Catch::Contains("not authorised (HTTP 401)"));
  CHECK_THAT(text, Catch::Contains("set GHOSTFLOW_TOKEN"));
  CHECK_THAT(text, Catch::Contains("ghostflowd token create"));
}

TEST_CASE("a token that cannot go into a header is a usage error", "[cli][errors]") {
  int code = 0;
  const std::string text = report_of(std::make_exception_ptr(TokenError("GHOSTFLOW_TOKEN holds a space")), code);
  CHECK(code == exit_code::usage);
  CHECK_THAT(text, Catch::Contains("GHOSTFLOW_TOKEN"));
}

TEST_CASE("connection refused names the URL and suggests ghostflowd serve", "[cli][errors]") {
  const std::string url = "http://127.0.0.1:" + closed_port();
  const ApiClient api(HttpClient(parse_server_url(url), std::chrono::seconds(5)));
  std::exception_ptr failure;
  try {
    api.health();
  } catch (...) {
    failure = std::current_exception();
  }
  REQUIRE(failure);
  int code = 0;
  const std::string text = report_of(failure, code);
  INFO(text);
  CHECK(code == exit_code::unreachable);
  CHECK_THAT(text, Catch::Contains("cannot reach the daemon at " + url));
  CHECK_THAT(text, Catch::Contains("ghostflowd serve"));
}

TEST_CASE("a daemon that accepts but never answers times out", "[cli][errors]") {
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::acceptor silent(ioc, {boost::asio::ip::make_address("127.0.0.1"), 0});  // listens, never reads
  const std::string url = "http://127.0.0.1:" + std::to_string(silent.local_endpoint().port());
  const ApiClient api(HttpClient(parse_server_url(url), std::chrono::milliseconds(300)));
  try {
    api.health();
    FAIL("no timeout");
  } catch (const ConnectionError& e) {
    CHECK_FALSE(e.refused);
    CHECK_THAT(e.reason, Catch::Contains("no answer within 300 ms"));
  }
}
