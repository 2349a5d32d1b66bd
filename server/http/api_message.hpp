#pragma once
// The request and response the API handler sees: plain data, no sockets and no Beast, so that the
// handler can be read (and called) without the transport, as in Beast's examples where
// handle_request takes a request and returns a response.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::server {

struct ApiRequest {
  std::string method;  // "GET", "POST", ...
  std::string target;  // origin form: "/v1/jobs?status=queued"
  std::string body;
};

struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  // extra: Location, Allow, Retry-After
};

using ApiHandler = std::function<ApiResponse(const ApiRequest&)>;

}  // namespace ghostflow::server
