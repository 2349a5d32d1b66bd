#include "sim/time/first_guess.hpp"

namespace ghostflow::sim {

void FirstGuess::predict(std::vector<Vec3>& guess) const {
  guess = last_;
  if (before_last_.size() != last_.size()) return;
  for (std::size_t n = 0; n < guess.size(); ++n) guess[n] = 2 * last_[n] - before_last_[n];
}

void FirstGuess::record(const std::vector<Vec3>& k) {
  before_last_.swap(last_);
  last_ = k;
}

void FirstGuess::save(StateWriter& w) const {
  w.positions(last_);
  w.positions(before_last_);
}

void FirstGuess::load(StateReader& r) {
  last_ = r.positions();
  before_last_ = r.positions();
}

}  // namespace ghostflow::sim
