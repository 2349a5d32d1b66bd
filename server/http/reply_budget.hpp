#pragma once
// The bytes of heavy answers (results, series, sweep tables) held in memory at once, all
// connections together (--max-reply-memory): an answer holds its bytes until its client has taken
// it, which a slow client may make 30 s. A new one waits for room on the handler pool (never on
// the I/O thread) up to a deadline, then is refused 503 server_busy. An answer larger than the
// whole budget goes when nothing else is held.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>

namespace ghostflow::server {

class ReplyBudget : public std::enable_shared_from_this<ReplyBudget> {
 public:
  // Releases its bytes when destroyed (the answer written, or the connection gone).
  class Hold {
   public:
    Hold(std::shared_ptr<ReplyBudget> budget, std::size_t bytes) : budget_(std::move(budget)), bytes_(bytes) {}
    Hold(Hold&&) noexcept = default;
    Hold& operator=(Hold&&) noexcept = default;
    ~Hold();

   private:
    std::shared_ptr<ReplyBudget> budget_;
    std::size_t bytes_;
  };

  // Create with std::make_shared: each hold keeps the budget alive.
  explicit ReplyBudget(std::size_t bytes) : limit_(bytes) {}

  // Room for `bytes` within `wait`, or nullopt.
  std::optional<Hold> reserve(std::size_t bytes, std::chrono::milliseconds wait);
  std::size_t held() const;
  std::size_t limit() const { return limit_; }

 private:
  void release(std::size_t bytes);
  const std::size_t limit_;
  mutable std::mutex mutex_;
  std::condition_variable freed_;
  std::size_t held_ = 0;
};

}  // namespace ghostflow::server
