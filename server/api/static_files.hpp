#pragma once
// The web page (server/web/, compiled in): GET / is its index.html, GET /static/<path> every other
// file. No token is needed for these: they hold no data, the page asks the API for that. Each
// answer carries its ETag (304 when If-None-Match names it: the page revalidates cheaply at every
// load, and never runs files older than the daemon) and a Content-Security-Policy that lets the
// page run only its own files: no inline script, nothing from another origin.
#include "api/request_target.hpp"

#include <optional>

namespace ghostflow::server {

// The answer when the target is the page's (/ or /static/...), else nullopt (an API path).
std::optional<ApiResponse> static_file(const ApiRequest& request, const RequestTarget& target);

}  // namespace ghostflow::server
