#include "commands.hpp"

#include "exit_codes.hpp"
#include "job_view.hpp"
#include "progress_bar.hpp"
#include "result_summary.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

namespace ghostflow::cli {

namespace {

constexpr auto reconnect_grace = std::chrono::seconds(15);

// The summary comes from the result when the daemon has one (a failed run keeps its partial
// result and error); otherwise from the last status, which names the error too.
std::string summary_of(const ApiClient& api, const std::string& id, const nlohmann::json& last_status) {
  try {
    return result_summary(api.result(id));
  } catch (const ApiError&) {
    return status_summary(last_status);
  }
}

}  // namespace

int wait_for_job(const ApiClient& api, const std::string& id, const WaitOptions& w) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto poll = std::chrono::duration<double>(w.poll_s);

  ProgressDisplay display(stderr, is_terminal(stderr));
  nlohmann::json job;
  std::string status;
  auto unreachable_since = clock::time_point();  // zero while the daemon answers
  for (;;) {
    try {
      job = api.job(id);
      unreachable_since = {};
    } catch (const ConnectionError&) {
      // A daemon restart takes a moment and its jobs survive it: keep asking for a while.
      const auto now = clock::now();
      if (unreachable_since == clock::time_point()) unreachable_since = now;
      if (now - unreachable_since > reconnect_grace) throw;
      std::this_thread::sleep_for(poll);
      continue;
    }
    status = job_status(job);
    if (!w.quiet) display.update(status, job_progress(job));
    if (is_final(status)) break;
    const std::chrono::duration<double> waited = clock::now() - start;
    if (w.max_wait_s > 0 && waited.count() >= w.max_wait_s) {
      display.finish();
      std::cerr << "ghostflow: job " << id << " is still " << status << " after " << w.max_wait_s
                << " s; `ghostflow wait " << id << "` to follow it again\n";
      return exit_code::still_running;
    }
    std::this_thread::sleep_for(poll);
  }
  display.finish();
  std::cout << summary_of(api, id, job) << std::flush;
  return status == "succeeded" ? exit_code::ok : exit_code::job_failed;
}

int cmd_wait(const ApiClient& api, const CliOptions& o) { return wait_for_job(api, o.id, o.wait); }

}  // namespace ghostflow::cli
