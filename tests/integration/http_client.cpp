#include "http_client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <sys/socket.h>
#include <sys/time.h>

#include <sstream>
#include <stdexcept>

namespace ghostflow::test {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

// Sync Beast calls have no timeouts of their own: the socket's SO_RCVTIMEO/SO_SNDTIMEO bound them.
template <class Socket>
void set_timeouts(Socket& s, double seconds) {
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(seconds);
  tv.tv_usec = static_cast<suseconds_t>((seconds - double(tv.tv_sec)) * 1e6);
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

}  // namespace

std::string HttpResponse::header(const std::string& name) const {
  std::istringstream in(headers_text);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    if (beast::iequals(line.substr(0, colon), name)) {
      std::string v = line.substr(colon + 1);
      while (!v.empty() && (v.front() == ' ')) v.erase(0, 1);
      while (!v.empty() && (v.back() == '\r' || v.back() == ' ')) v.pop_back();
      return v;
    }
  }
  return "";
}

nlohmann::json HttpResponse::json() const {
  try {
    return nlohmann::json::parse(body);
  } catch (const std::exception& e) {
    throw std::runtime_error("response " + std::to_string(status) + " is not JSON: " + body.substr(0, 500));
  }
}

namespace {

template <class Socket>
HttpResponse exchange(Socket& socket, const std::string& host, const std::string& method, const std::string& target,
                      const std::string& body, double timeout_s, const RequestHeaders& headers) {
  set_timeouts(socket, timeout_s);
  http::request<http::string_body> req{http::string_to_verb(method), target, 11};
  req.set(http::field::host, host);
  req.set(http::field::content_type, "application/json");
  for (const auto& [name, value] : headers) req.set(name, value);
  req.body() = body;
  req.prepare_payload();
  http::write(socket, req);

  beast::flat_buffer buffer;
  HttpResponse out = read_http_response(socket, buffer);
  beast::error_code ec;
  socket.shutdown(Socket::shutdown_both, ec);
  return out;
}

template <class Socket>
HttpResponse read_response(Socket& socket, beast::flat_buffer& buffer) {
  http::response_parser<http::string_body> parser;
  parser.body_limit(256u << 20);
  http::read(socket, buffer, parser);
  const auto& res = parser.get();

  HttpResponse out;
  out.status = int(res.result_int());
  out.content_type = std::string(res[http::field::content_type]);
  out.body = res.body();
  for (const auto& field : res) out.headers_text += std::string(field.name_string()) + ": " + std::string(field.value()) + "\r\n";
  return out;
}

}  // namespace

HttpResponse http_request(unsigned short port, const std::string& method, const std::string& target,
                          const std::string& body, double timeout_s, const RequestHeaders& headers) {
  net::io_context io;
  tcp::socket socket(io);
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  return exchange(socket, "127.0.0.1:" + std::to_string(port), method, target, body, timeout_s, headers);
}

HttpResponse http_request_unix(const std::string& path, const std::string& method, const std::string& target,
                               const std::string& body, double timeout_s, const RequestHeaders& headers) {
  net::io_context io;
  net::local::stream_protocol::socket socket(io);
  socket.connect(net::local::stream_protocol::endpoint(path));
  return exchange(socket, "localhost", method, target, body, timeout_s, headers);
}

HttpResponse read_http_response(tcp::socket& socket, beast::flat_buffer& buffer) { return read_response(socket, buffer); }

HttpResponse read_http_response(net::local::stream_protocol::socket& socket, beast::flat_buffer& buffer) {
  return read_response(socket, buffer);
}

}  // namespace ghostflow::test
