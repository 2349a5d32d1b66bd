// The global area penalty: its forces are minus the gradient of its energy, it is zero at rest
// and under rigid motions, and it pulls a stretched membrane back without net force.
#include "sim/membrane/global_area.hpp"

#include "force_term_checks.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ghostflow::sim;

TEST_CASE("global area forces equal minus the finite-difference gradient of its energy", "[membrane]") {
  const TriMesh m = make_cubed_sphere(4, 1.0);
  GlobalAreaPenalty term(m, 50.0);
  const Positions x = ghostflow::test::jittered(m, 0.05, 3);
  const auto [worst, scale] = ghostflow::test::force_gradient_mismatch(term, x, 7);
  REQUIRE(scale > 0);
  CHECK(worst < 1e-6 * scale);
}

TEST_CASE("global area penalty: zero at rest and under rigid motions, no net force, and it resists stretching",
          "[membrane]") {
  const TriMesh m = make_cubed_sphere(6, 1.0);
  GlobalAreaPenalty term(m, 10.0);
  CHECK(term.energy(m.nodes) == Approx(0).margin(1e-14));
  const Positions moved = ghostflow::test::rigidly_moved(m.nodes);
  CHECK(term.energy(moved) == Approx(0).margin(1e-12));

  Positions stretched = m.nodes;
  for (auto& p : stretched) p *= 1.1;  // area + 21 %
  std::vector<Vec3> f(stretched.size(), Vec3::Zero());
  term.add_forces(stretched, f);
  Vec3 net = Vec3::Zero();
  double inward = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    net += f[i];
    inward -= f[i].dot(stretched[i].normalized());
  }
  CHECK(net.norm() < 1e-10);
  CHECK(inward > 0);  // it pulls the membrane back towards its rest area
  CHECK(term.energy(stretched) == Approx(0.5 * 10.0 * std::pow(term.area(stretched) - term.rest_area(), 2) / term.rest_area()));
}
