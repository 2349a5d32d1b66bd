#include "sim/membrane/force_term.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::sim {

void ForceTerm::add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) {
  // Step size relative to the positions' and the direction's scale, so that the difference
  // quotient neither drowns in round-off nor leaves the linear range.
  double vmax = 0, xmax = 0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    vmax = std::max(vmax, v[n].cwiseAbs().maxCoeff());
    xmax = std::max(xmax, x[n].cwiseAbs().maxCoeff());
  }
  if (!(vmax > 0)) return;
  const double eps = 1e-6 * std::max(xmax, 1.0) / vmax;
  xp_.resize(x.size());
  xm_.resize(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) {
    xp_[n] = x[n] + eps * v[n];
    xm_[n] = x[n] - eps * v[n];
  }
  fp_.assign(x.size(), Vec3::Zero());
  fm_.assign(x.size(), Vec3::Zero());
  add_forces(xp_, fp_);
  add_forces(xm_, fm_);
  for (std::size_t n = 0; n < x.size(); ++n) out[n] += (fp_[n] - fm_[n]) / (2 * eps);
}

}  // namespace ghostflow::sim
