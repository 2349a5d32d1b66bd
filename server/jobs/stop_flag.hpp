#pragma once
// Why a running job should stop. Set by the HTTP thread (cancel) or by the shutdown; read by the
// engine once per step through ResultSink::cancel_requested(), so it must be cheap and lock-free.
#include <atomic>

namespace ghostflow::server {

class StopFlag {
 public:
  // cancel: the user's; shutdown: the daemon stops (the job is queued again); wall_limit: the job
  // ran past --max-job-wall (it fails with wall_time_exceeded).
  enum class Reason { none, cancel, shutdown, wall_limit };

  // The first reason wins: a job the user cancelled stays cancelled when the daemon then stops.
  // True if this call set it (the first request).
  bool request(Reason r) {
    Reason expected = Reason::none;
    return reason_.compare_exchange_strong(expected, r);
  }
  bool requested() const { return reason_.load(std::memory_order_relaxed) != Reason::none; }
  Reason reason() const { return reason_.load(); }
  // The job stops after a checkpoint (its outputs so far all stored), not at once.
  bool checkpoint_first() const {
    const Reason r = reason();
    return r == Reason::shutdown || r == Reason::wall_limit;
  }

 private:
  std::atomic<Reason> reason_{Reason::none};
};

}  // namespace ghostflow::server
