#pragma once
// A minimal synchronous HTTP/1.1 client for the integration tests (Boost.Beast), one connection
// per request, loopback (or the daemon's Unix socket) only, with send and receive timeouts so that a hung daemon fails a test
// instead of hanging it.
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace ghostflow::test {

struct HttpResponse {
  int status = 0;
  std::string content_type;
  std::string body;
  std::string header(const std::string& name) const;
  nlohmann::json json() const;  // throws (with the body in the message) if it is not JSON
  std::string headers_text;     // every header, "Name: value\r\n" each
};

// Extra request headers: {"Authorization", "Bearer ..."}, ...
using RequestHeaders = std::vector<std::pair<std::string, std::string>>;

// `method`: "GET", "POST", ...; `target`: "/v1/jobs?status=queued".
HttpResponse http_request(unsigned short port, const std::string& method, const std::string& target,
                          const std::string& body = "", double timeout_s = 10.0, const RequestHeaders& headers = {});
// The same over the daemon's Unix socket (`socket`: its path).
HttpResponse http_request_unix(const std::string& socket, const std::string& method, const std::string& target,
                               const std::string& body = "", double timeout_s = 10.0,
                               const RequestHeaders& headers = {});
// Reads one whole response from a connected socket (bytes already read wait in `buffer`).
HttpResponse read_http_response(boost::asio::ip::tcp::socket& socket, boost::beast::flat_buffer& buffer);
HttpResponse read_http_response(boost::asio::local::stream_protocol::socket& socket, boost::beast::flat_buffer& buffer);

}  // namespace ghostflow::test
