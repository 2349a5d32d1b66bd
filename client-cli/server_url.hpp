#pragma once
// Where the daemon is: --server beats GHOSTFLOW_URL beats the default, and the URL is checked here,
// once, so that every later request can assume a host, a port and a path prefix.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::cli {

inline constexpr const char* default_server_url = "http://127.0.0.1:8787";

struct ServerUrl {
  std::string host;    // name or address, without IPv6 brackets ("localhost" for a socket)
  std::string port;    // always set: "80" when the URL gives none
  std::string prefix;  // path prefix without a trailing '/' ("" or "/ghostflow" behind a proxy)
  std::string text;    // as the user wrote it, for messages
  // unix:PATH: the daemon's Unix socket on this machine (`ghostflowd serve --listen unix:PATH`),
  // where the daemon knows the user by their uid and needs no token; "" over TCP.
  std::string socket;

  // Request target for an API path: prefix + path + "?" + encoded query.
  std::string target(const std::string& api_path,
                     const std::vector<std::pair<std::string, std::string>>& query = {}) const;
};

struct UrlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses "http://host[:port][/prefix]"; a bare "host:port" is taken as http; "unix:/PATH" is the
// daemon's socket. Throws UrlError for any other scheme (https needs a TLS-terminating proxy in
// front of ghostflowd) or a bad URL.
ServerUrl parse_server_url(const std::string& text);

}  // namespace ghostflow::cli
