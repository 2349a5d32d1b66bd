#pragma once
// `ghostflowd serve`: the HTTP job service.
#include "serve_options.hpp"

namespace ghostflow::server {

// Runs until SIGTERM or SIGINT. Exit status: 0 after a clean shutdown, 1 if it cannot start.
int serve_command(const ServeOptions& options);

}  // namespace ghostflow::server
