#pragma once
// A running job's store writes wait out a failing store (the disk full, the database locked past
// its busy timeout) instead of costing the job: the write is tried again after a back-off that
// doubles from 0.1 s to 5 s, for as long as the failure lasts. The first failure and the recovery
// are logged (store.write_waiting, store.write_recovered).
#include "store/sqlite_db.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <string>

namespace ghostflow::server {

// The state of one job's writes: whether the last one failed, and when to try again.
class StoreRetry {
 public:
  using Clock = std::chrono::steady_clock;
  StoreRetry(long long job_id, std::string what) : job_id_(job_id), what_(std::move(what)) {}

  bool failing() const { return since_.has_value(); }
  // Whether a write may be tried now (always, unless the last one failed within its back-off).
  bool due(Clock::time_point now) const { return !since_ || now >= retry_at_; }
  // Runs `write` once: true when it went through; false (the error noted, the next try scheduled)
  // when the store refused it. Errors other than the store's go on.
  bool attempt(const std::function<void()>& write);

 private:
  long long job_id_;
  std::string what_;
  std::optional<Clock::time_point> since_;  // the first failure of this run of failures
  Clock::time_point retry_at_;
  std::chrono::milliseconds backoff_{0};
};

// Runs `write` until the store takes it, waiting out failures as above; rethrows the store's
// error once `give_up()` says so (the daemon shutting down: the next start requeues the job).
void write_until_stored(long long job_id, const std::string& what, const std::function<void()>& write,
                        const std::function<bool()>& give_up);

}  // namespace ghostflow::server
