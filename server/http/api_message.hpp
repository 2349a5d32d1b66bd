#pragma once
// The request and response the API handler sees: plain data, no sockets and no Beast, so that the
// handler can be read (and called) without the transport, as in Beast's examples where
// handle_request takes a request and returns a response.
#include "files/no_follow.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::server {

// The user on this machine at the other end of a Unix-socket connection (SO_PEERCRED): the
// kernel says who it is, so no token is needed.
struct LocalPeer {
  unsigned uid = 0;
  std::string user;  // the account's name ("uid1234" when it has none)
};

struct ApiRequest {
  std::string method;  // "GET", "POST", ...
  std::string target;  // origin form: "/v1/jobs?status=queued"
  std::string body;
  std::string authorization = {};  // the Authorization header, "" when absent; never logged
  std::string if_none_match{};  // the page's files answer 304 when it names their ETag
  std::optional<LocalPeer> local_peer{};  // a Unix-socket connection's user; nullopt over TCP
};

struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  // extra: Location, Allow, Retry-After
  // When set, the body is this open file, streamed from disk (a snapshot may be large); `body` is
  // unused. Opened by the handler (files/no_follow.hpp): the transport never resolves a path.
  std::shared_ptr<const FileDescriptor> file{};
};

using ApiHandler = std::function<ApiResponse(const ApiRequest&)>;

// What the HTTP server calls. A cheap request (health, a job's status, a submission) is answered
// on the I/O thread, in order; one that may read or encode much (a series, a result, a sweep
// table) runs on the handler pool, so that it never holds up the accept loop or the answers to
// other clients. The two handlers are separate because the pool's threads must not share the I/O
// thread's store connection.
struct ApiHandlers {
  std::function<bool(const ApiRequest&)> is_heavy;
  ApiHandler on_io_thread;
  ApiHandler on_pool;  // called on one of the pool's threads, several at a time
};

}  // namespace ghostflow::server
