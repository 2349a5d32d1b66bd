#pragma once
// One function per subcommand. Each returns the exit status (exit_codes.hpp) and throws
// ApiError, ConnectionError or LocalError for main() to report; output goes to stdout, progress
// and messages to stderr.
#include "api_client.hpp"
#include "cli_options.hpp"

#include <stdexcept>
#include <string>

namespace ghostflow::cli {

// A file of ours could not be read or written.
struct LocalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int cmd_submit(const ApiClient& api, const CliOptions& o);
int cmd_list(const ApiClient& api, const CliOptions& o);
int cmd_status(const ApiClient& api, const CliOptions& o);
int cmd_wait(const ApiClient& api, const CliOptions& o);
int cmd_fetch(const ApiClient& api, const CliOptions& o);
int cmd_cancel(const ApiClient& api, const CliOptions& o);
int cmd_plot(const ApiClient& api, const CliOptions& o);
int cmd_sweeps(const ApiClient& api, const CliOptions& o);
int cmd_sweep(const ApiClient& api, const CliOptions& o);
int cmd_report(const ApiClient& api, const CliOptions& o);
int cmd_plan(const ApiClient& api, const CliOptions& o);
int cmd_whoami(const ApiClient& api, const CliOptions& o);
// submit --tolerance: the plan's choice, with a companion estimate and the tolerance.
int submit_planned(const ApiClient& api, const CliOptions& o);

// Follows job `id` until it is final (or max_wait runs out), then prints its summary.
int wait_for_job(const ApiClient& api, const std::string& id, const WaitOptions& w);
// Follows every child of sweep `id` until none is queued or running, then prints the children;
// exit 0 only if all of them succeeded.
int wait_for_sweep(const ApiClient& api, const std::string& id, const WaitOptions& w);

}  // namespace ghostflow::cli
