#pragma once
// The first guess of an implicit step's solve: the same stage's solutions of the last two steps,
// extrapolated linearly in time, 2 k^{n-1} - k^{n-2}. The solution k (a velocity) moves smoothly
// with the step, since the L-stable steps damp its stiff part, so the one-step-old solution is off
// by O(dt) and the extrapolation by O(dt^2); GMRES then only has to reduce a smaller residual
// (stiff_solve.hpp). With one solution (the first step after the start) it is that solution; with
// none, empty (GMRES starts from zero).
#include "sim/state_archive.hpp"
#include "sim/types.hpp"

#include <vector>

namespace ghostflow::sim {

class FirstGuess {
 public:
  // Into `guess` (resized; left empty when there is no history).
  void predict(std::vector<Vec3>& guess) const;
  // The step's converged solution.
  void record(const std::vector<Vec3>& k);
  void save(StateWriter& w) const;
  void load(StateReader& r);

 private:
  std::vector<Vec3> last_, before_last_;
};

}  // namespace ghostflow::sim
