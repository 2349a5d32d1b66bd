#pragma once
// One HTTP/1.1 exchange with the daemon per call, blocking for the caller. Beast sits behind this
// header alone, so the rest of the client compiles without Boost and can be tested without sockets.
#include "server_url.hpp"

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

namespace ghostflow::cli {

enum class Method { get, post };

struct HttpResponse {
  int status = 0;
  std::string content_type;
  std::string body;
};

// The daemon could not be reached or the exchange broke off: no HTTP status to show.
struct ConnectionError : std::runtime_error {
  ConnectionError(std::string url, std::string reason)
      : std::runtime_error("cannot reach " + url + ": " + reason), url(std::move(url)), reason(std::move(reason)) {}
  std::string url;
  std::string reason;   // "Connection refused", "no answer within 30 s", ...
  bool refused = false;  // nothing listens there: most often the daemon is not started
};

class HttpClient {
 public:
  // `timeout` bounds each stage (resolve+connect, write, read) of every exchange. `bearer_token`,
  // when given, goes with every request as "Authorization: Bearer ..." (see access_token.hpp).
  HttpClient(ServerUrl server, std::chrono::milliseconds timeout, std::optional<std::string> bearer_token = {});

  HttpResponse request(Method method, const std::string& target, const std::string& body = {},
                       const std::string& content_type = "application/json") const;

  const ServerUrl& server() const { return server_; }

 private:
  ServerUrl server_;
  std::chrono::milliseconds timeout_;
  std::optional<std::string> bearer_token_;
};

}  // namespace ghostflow::cli
