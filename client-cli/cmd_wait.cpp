#include "commands.hpp"

#include "exit_codes.hpp"
#include "job_view.hpp"
#include "progress_bar.hpp"
#include "result_summary.hpp"
#include "sweep_view.hpp"

#include <chrono>
#include <cstdio>
#include <functional>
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

struct Followed {
  nlohmann::json last;     // the last answer
  bool final = false;      // false: max_wait ran out first
};

// Asks `get` every poll interval until `final` says the answer will not change, showing each
// answer through `show`. One loop for a job and a sweep alike, so both ride out a daemon restart.
Followed follow(const std::function<nlohmann::json()>& get, const std::function<bool(const nlohmann::json&)>& final,
                const std::function<void(const nlohmann::json&)>& show, const WaitOptions& w) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto poll = std::chrono::duration<double>(w.poll_s);
  Followed f;
  auto unreachable_since = clock::time_point();  // zero while the daemon answers
  for (;;) {
    try {
      f.last = get();
      unreachable_since = {};
    } catch (const ConnectionError&) {
      // A daemon restart takes a moment and its jobs survive it: keep asking for a while.
      const auto now = clock::now();
      if (unreachable_since == clock::time_point()) unreachable_since = now;
      if (now - unreachable_since > reconnect_grace) throw;
      std::this_thread::sleep_for(poll);
      continue;
    }
    show(f.last);
    if (final(f.last)) {
      f.final = true;
      return f;
    }
    const std::chrono::duration<double> waited = clock::now() - start;
    if (w.max_wait_s > 0 && waited.count() >= w.max_wait_s) return f;
    std::this_thread::sleep_for(poll);
  }
}

}  // namespace

int wait_for_job(const ApiClient& api, const std::string& id, const WaitOptions& w) {
  ProgressDisplay display(stderr, is_terminal(stderr));
  const Followed f = follow([&] { return api.job(id); }, [](const nlohmann::json& j) { return is_final(job_status(j)); },
                            [&](const nlohmann::json& j) {
                              if (!w.quiet) display.update(job_status(j), job_progress(j));
                            },
                            w);
  display.finish();
  const std::string status = job_status(f.last);
  if (!f.final) {
    std::cerr << "ghostflow: job " << id << " is still " << status << " after " << w.max_wait_s
              << " s; `ghostflow wait " << id << "` to follow it again\n";
    return exit_code::still_running;
  }
  std::cout << summary_of(api, id, f.last) << std::flush;
  return status == "succeeded" ? exit_code::ok : exit_code::job_failed;
}

int wait_for_sweep(const ApiClient& api, const std::string& id, const WaitOptions& w) {
  ProgressDisplay display(stderr, is_terminal(stderr));
  const Followed f = follow([&] { return api.sweep(id); }, sweep_is_final,
                            [&](const nlohmann::json& s) {
                              if (w.quiet) return;
                              const SweepProgress p = sweep_progress(s);
                              display.update(p.status, p.progress);
                            },
                            w);
  display.finish();
  const SweepCounts c = sweep_counts(f.last);
  if (!f.final) {
    std::cerr << "ghostflow: sweep " << id << " is not finished after " << w.max_wait_s << " s (" << counts_text(c)
              << "); `ghostflow sweep " << id << "` shows where it stands\n";
    return exit_code::still_running;
  }
  std::cout << sweep_jobs_table(f.last) << std::flush;
  const bool all_succeeded = c.total() > 0 && c.succeeded == c.total();
  if (all_succeeded) std::cerr << "`ghostflow report " << id << "` compares them\n";
  return all_succeeded ? exit_code::ok : exit_code::job_failed;
}

int cmd_wait(const ApiClient& api, const CliOptions& o) { return wait_for_job(api, o.id, o.wait); }

}  // namespace ghostflow::cli
