#include "http/reply_budget.hpp"

namespace ghostflow::server {

ReplyBudget::Hold::~Hold() {
  if (budget_) budget_->release(bytes_);
}

std::optional<ReplyBudget::Hold> ReplyBudget::reserve(std::size_t bytes, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  const auto fits = [&] { return held_ == 0 || held_ + bytes <= limit_; };
  if (!freed_.wait_for(lock, wait, fits)) return std::nullopt;
  held_ += bytes;
  return Hold(shared_from_this(), bytes);
}

std::size_t ReplyBudget::held() const {
  std::lock_guard lock(mutex_);
  return held_;
}

void ReplyBudget::release(std::size_t bytes) {
  {
    std::lock_guard lock(mutex_);
    held_ -= bytes;
  }
  freed_.notify_all();
}

}  // namespace ghostflow::server
