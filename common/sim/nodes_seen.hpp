#pragma once
// The nodes a force term's kept state was computed at (its own capsule's range of the run's node
// array), to tell whether a later call is at the same positions: the products of a Krylov solve
// (and of the power iteration) all act at one x, and the step's force evaluation at that x
// precedes them.
#include "sim/types.hpp"

#include <algorithm>

namespace ghostflow::sim {

class NodesSeen {
 public:
  // Exactly the nodes last remembered (a non-finite position never compares equal).
  bool same(const Positions& x, std::size_t first, std::size_t count) const {
    return nodes_.size() == count && std::equal(nodes_.begin(), nodes_.end(), x.begin() + long(first));
  }
  void remember(const Positions& x, std::size_t first, std::size_t count) {
    nodes_.assign(x.begin() + long(first), x.begin() + long(first + count));
  }

 private:
  Positions nodes_;
};

}  // namespace ghostflow::sim
