#include "first_guess.hpp"

#include <algorithm>

namespace ghostflow::sim {

void FirstGuess::predict(std::vector<Vec3>& guess) const {
  guess = last_;
  if (before_last_.size() != last_.size()) return;
  for (std::size_t n = 0; n < guess.size(); ++n) guess[n] = 2 * last_[n] - before_last_[n];
}

void FirstGuess::record(const std::vector<Vec3>& k, int iterations) {
  before_last_.swap(last_);
  last_ = k;
  last_iterations_ = iterations;
}

int FirstGuess::restart(int longest) const {
  if (last_iterations_ < 0) return longest;
  return std::clamp(2 * last_iterations_ + 10, std::min(20, longest), longest);
}

void FirstGuess::save(StateWriter& w) const {
  w.positions(last_);
  w.positions(before_last_);
  w.integer(last_iterations_);
}

void FirstGuess::load(StateReader& r) {
  last_ = r.positions();
  before_last_ = r.positions();
  last_iterations_ = int(r.integer());
}

}  // namespace ghostflow::sim
