#pragma once
// Checks every force term's tests share.
#include "sim/membrane/force_term.hpp"
#include "sim/membrane/mesh.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace ghostflow::test {

// The mesh's nodes stretched by `stretch` (component by component) and each moved by up to
// `amplitude` in each coordinate: a deformed membrane without symmetries.
inline sim::Positions jittered(const sim::TriMesh& m, double amplitude, unsigned seed,
                               const sim::Vec3& stretch = sim::Vec3::Ones()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  sim::Positions x = m.nodes;
  for (auto& p : x) p = p.cwiseProduct(stretch) + sim::Vec3(u(rng), u(rng), u(rng));
  return x;
}

// The term's forces alone (it adds into a vector, which starts at zero here).
inline std::vector<sim::Vec3> forces_of(sim::ForceTerm& term, const sim::Positions& x) {
  std::vector<sim::Vec3> f(x.size(), sim::Vec3::Zero());
  term.add_forces(x, f);
  return f;
}

// The mesh's nodes turned by 0.7 rad about (1, 2, 3) and translated: a rigid motion without
// symmetries, under which a membrane's energy does not change.
inline sim::Positions rigidly_moved(const sim::Positions& nodes) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, sim::Vec3(1, 2, 3).normalized()).toRotationMatrix();
  sim::Positions moved = nodes;
  for (auto& p : moved) p = R * p + sim::Vec3(0.3, -1, 2);
  return moved;
}

struct Difference {
  double worst = 0;  // largest |a_n - b_n|
  double scale = 0;  // largest |a_n|
};

// How far two node fields (forces) are apart, against the size of the first.
inline Difference largest_difference(const std::vector<sim::Vec3>& a, const std::vector<sim::Vec3>& b) {
  Difference d;
  for (std::size_t n = 0; n < a.size(); ++n) {
    d.worst = std::max(d.worst, (a[n] - b[n]).norm());
    d.scale = std::max(d.scale, a[n].norm());
  }
  return d;
}

struct GradientMismatch {
  double worst = 0;  // largest |F + dE/dX| over the coordinates checked
  double scale = 0;  // largest |dE/dX| there
};

// The term's forces at x against minus the central difference of its energy (step 1e-6), on every
// `stride`-th node: forces that are the exact derivative of the discrete energy agree to ~1e-8.
inline GradientMismatch force_gradient_mismatch(sim::ForceTerm& term, const sim::Positions& x, std::size_t stride) {
  std::vector<sim::Vec3> f(x.size(), sim::Vec3::Zero());
  term.add_forces(x, f);
  GradientMismatch m;
  const double e = 1e-6;
  for (std::size_t n = 0; n < x.size(); n += stride)
    for (int c = 0; c < 3; ++c) {
      sim::Positions xp = x, xm = x;
      xp[n][c] += e;
      xm[n][c] -= e;
      const double grad = (term.energy(xp) - term.energy(xm)) / (2 * e);
      m.worst = std::max(m.worst, std::abs(f[n][c] + grad));
      m.scale = std::max(m.scale, std::abs(grad));
    }
  return m;
}

}  // namespace ghostflow::test
