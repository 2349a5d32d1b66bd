#include "listen_address.hpp"

#include <boost/asio/io_context.hpp>

#include <charconv>
#include <string_view>
#include <stdexcept>

namespace ghostflow::server {

namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr std::string_view socket_scheme = "unix:";

std::invalid_argument bad_listen(const std::string& text, const std::string& why) {
  return std::invalid_argument("--listen '" + text + "': " + why +
                               " (expected HOST:PORT, e.g. 127.0.0.1:8787, [::1]:8787 or 0.0.0.0:0, or unix:PATH, "
                               "e.g. unix:/run/ghostflow/ghostflow.sock)");
}

tcp::endpoint resolve_tcp(const std::string& host_port) {
  const auto bad = [&](const std::string& why) { return bad_listen(host_port, why); };
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos || colon == 0) throw bad("no port");
  std::string host = host_port.substr(0, colon);
  const std::string port = host_port.substr(colon + 1);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value > 65535)
    throw bad("the port must be a number in [0, 65535]");

  net::io_context io;
  tcp::resolver resolver(io);
  boost::system::error_code rc;
  const auto results = resolver.resolve(host, port, tcp::resolver::numeric_service, rc);
  if (rc || results.empty()) throw bad("cannot resolve host '" + host + "': " + rc.message());
  return results.begin()->endpoint();
}

}  // namespace

ListenAddress parse_listen_address(const std::string& text) {
  if (text.rfind(socket_scheme, 0) != 0) return {resolve_tcp(text), {}};
  const std::filesystem::path path = text.substr(socket_scheme.size());
  if (path.empty() || !path.is_absolute()) throw bad_listen(text, "a socket's path must be absolute");
  // sockaddr_un holds 108 bytes, the terminating NUL included.
  if (path.string().size() > 107) throw bad_listen(text, "a socket's path has at most 107 characters");
  return {std::nullopt, path};
}

std::string to_text(const ListenAddress& a) {
  return a.tcp ? to_text(*a.tcp) : std::string(socket_scheme) + a.socket.string();
}

std::string to_text(const tcp::endpoint& e) {
  const auto a = e.address();
  const std::string host = a.is_v6() ? "[" + a.to_string() + "]" : a.to_string();
  return host + ":" + std::to_string(e.port());
}

}  // namespace ghostflow::server
