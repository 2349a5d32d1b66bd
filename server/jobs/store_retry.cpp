#include "jobs/store_retry.hpp"

#include "log_text.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

namespace ghostflow::server {

namespace {

constexpr auto first_backoff = std::chrono::milliseconds(100);
constexpr auto max_backoff = std::chrono::milliseconds(5000);

}  // namespace

bool StoreRetry::attempt(const std::function<void()>& write) {
  const auto now = Clock::now();
  try {
    write();
  } catch (const SqliteError& e) {
    if (!since_) {
      since_ = now;
      spdlog::warn("store.write_waiting id={} what={} error={} (the job waits, and is paused once its backlog is "
                   "full; {})",
                   job_id_, what_, log_quoted(e.what()),
                   e.disk_full() ? "free space on the data directory's disk" : "the store is busy or failing");
    }
    backoff_ = backoff_.count() == 0 ? first_backoff : std::min(backoff_ * 2, max_backoff);
    retry_at_ = now + backoff_;
    return false;
  }
  if (since_) {
    spdlog::info("store.write_recovered id={} what={} after_s={:.1f}", job_id_, what_,
                 std::chrono::duration<double>(now - *since_).count());
    since_.reset();
    backoff_ = {};
  }
  return true;
}

void write_until_stored(long long job_id, const std::string& what, const std::function<void()>& write,
                        const std::function<bool()>& give_up) {
  StoreRetry retry(job_id, what);
  while (!retry.attempt(write)) {
    while (!retry.due(StoreRetry::Clock::now())) {
      if (give_up()) return write();  // once more: if it fails again, its error is the caller's
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
}

}  // namespace ghostflow::server
