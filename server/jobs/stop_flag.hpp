#pragma once
// Why a running job should stop. Set by the HTTP thread (cancel) or by the shutdown; read by the
// engine once per step through ResultSink::cancel_requested(), so it must be cheap and lock-free.
#include <atomic>

namespace ghostflow::server {

class StopFlag {
 public:
  enum class Reason { none, cancel, shutdown };

  // The first reason wins: a job the user cancelled stays cancelled when the daemon then stops.
  // True if this call set it (the first request).
  bool request(Reason r) {
    Reason expected = Reason::none;
    return reason_.compare_exchange_strong(expected, r);
  }
  bool requested() const { return reason_.load(std::memory_order_relaxed) != Reason::none; }
  Reason reason() const { return reason_.load(); }

 private:
  std::atomic<Reason> reason_{Reason::none};
};

}  // namespace ghostflow::server
