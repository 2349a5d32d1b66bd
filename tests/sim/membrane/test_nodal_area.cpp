// The area-dilation term on node patches: its forces are minus the gradient of its energy, it is
// zero at rest and under rigid motions, has no net force or torque, and under a uniform dilation
// it is the per-element term exactly (every element and every patch then has the same J).
#include "sim/membrane/nodal_area.hpp"

#include "force_term_checks.hpp"

#include "sim/membrane/elastic_fem.hpp"
#include "sim/membrane/membrane_forces.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace ghostflow::sim;
using ghostflow::test::forces_of;
using ghostflow::test::jittered;

TEST_CASE("nodal area forces equal minus the finite-difference gradient of its energy", "[membrane]") {
  const TriMesh m = make_cubed_sphere(4, 1.0);
  NodalAreaDilation term(m, 30.0);
  const Positions x = jittered(m, 0.05, 5, Vec3(1.1, 0.95, 1.0));
  const auto [worst, scale] = ghostflow::test::force_gradient_mismatch(term, x, 5);
  REQUIRE(scale > 0);
  CHECK(worst < 1e-6 * scale);
}

TEST_CASE("nodal area term: zero at rest and under rigid motions, no net force or torque", "[membrane]") {
  const TriMesh m = make_cubed_sphere(6, 1.0);
  NodalAreaDilation term(m, 10.0);
  CHECK(term.energy(m.nodes) == Approx(0).margin(1e-14));
  const Positions moved = ghostflow::test::rigidly_moved(m.nodes);
  CHECK(term.energy(moved) == Approx(0).margin(1e-12));
  double rigid = 0;
  for (const Vec3& f : forces_of(term, moved)) rigid = std::max(rigid, f.norm());
  CHECK(rigid < 1e-10);

  const Positions x = jittered(m, 0.04, 9, Vec3(1.1, 0.95, 1.0));
  const std::vector<Vec3> f = forces_of(term, x);
  Vec3 net = Vec3::Zero(), torque = Vec3::Zero();
  double largest = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    net += f[i];
    torque += x[i].cross(f[i]);
    largest = std::max(largest, f[i].norm());
  }
  REQUIRE(largest > 0);
  CHECK(net.norm() < 1e-12 * largest * double(f.size()));
  CHECK(torque.norm() < 1e-12 * largest * double(f.size()));
}

TEST_CASE("under a uniform dilation the nodal area term is the per-element one: energy and forces", "[membrane]") {
  // Evans-Skalak with mu = 0 is K/2 (J - 1)^2 per element; the nodal term with the same K.
  const TriMesh m = make_cubed_sphere(8, 1.0);
  const double K = 40.0;
  ElasticFem elements(m, StrainEnergy(LawType::evans_skalak, 0.0, K), 1);
  NodalAreaDilation nodes(m, K);
  Positions x = m.nodes;
  for (auto& p : x) p *= 1.05;
  CHECK(nodes.energy(x) == Approx(elements.energy(x)).epsilon(1e-12));
  const auto [worst, scale] = ghostflow::test::largest_difference(forces_of(elements, x), forces_of(nodes, x));
  REQUIRE(scale > 0);
  CHECK(worst < 1e-10 * scale);
  for (const double j : nodes.node_area_ratios(x)) CHECK(j == Approx(1.05 * 1.05));
}

TEST_CASE("area_discretisation node moves Evans-Skalak's area term from the elements to the nodes", "[membrane]") {
  const TriMesh m = make_cubed_sphere(5, 1.0);
  CapsuleSpec c;
  c.membrane.law = LawType::evans_skalak;
  c.membrane.G = 0.1;
  c.membrane.beta = 50;
  c.membrane.area_discretisation = AreaDiscretisation::node;
  MembraneForces both({m}, {c}, 1);
  // The sum of the shear part per element (beta 0) and K = beta / G on the nodes.
  ElasticFem shear(m, StrainEnergy(LawType::evans_skalak, 1.0 / 0.1, 0.0), 1);
  NodalAreaDilation dilation(m, 50 / 0.1);
  const Positions x = jittered(m, 0.03, 2, Vec3(1.1, 0.95, 1.0));
  std::vector<Vec3> f;
  both.forces(x, f);
  std::vector<Vec3> expected(x.size(), Vec3::Zero());
  shear.add_forces(x, expected);
  dilation.add_forces(x, expected);
  const auto [worst, scale] = ghostflow::test::largest_difference(f, expected);
  REQUIRE(scale > 0);
  CHECK(worst < 1e-12 * scale);
  CHECK(both.energy(x) == Approx(shear.energy(x) + dilation.energy(x)));
}

TEST_CASE("the nodal area term's exact force derivative equals the central difference of its forces and is symmetric",
          "[membrane]") {
  const TriMesh m = make_cubed_sphere(5, 1.0);
  NodalAreaDilation term(m, 40.0);
  const Positions x = jittered(m, 0.04, 11, Vec3(1.1, 0.95, 1.0));
  std::mt19937 rng(4);
  std::normal_distribution<double> gauss;
  std::vector<Vec3> u(x.size()), v(x.size());
  for (auto& e : u) e = Vec3(gauss(rng), gauss(rng), gauss(rng));
  for (auto& e : v) e = Vec3(gauss(rng), gauss(rng), gauss(rng));
  std::vector<Vec3> exact(x.size(), Vec3::Zero()), difference(x.size(), Vec3::Zero()), Hu(x.size(), Vec3::Zero());
  term.add_force_derivative(x, v, exact);
  term.ForceTerm::add_force_derivative(x, v, difference);  // the central difference of the forces
  term.add_force_derivative(x, u, Hu);
  double worst = 0, scale = 0, uHv = 0, vHu = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, (exact[i] - difference[i]).norm());
    scale = std::max(scale, exact[i].norm());
    uHv += u[i].dot(exact[i]);
    vHu += v[i].dot(Hu[i]);
  }
  REQUIRE(scale > 0);
  CHECK(worst < 1e-6 * scale);
  CHECK(uHv == Approx(vHu).epsilon(1e-10));
}

TEST_CASE("node patches on the second of two capsules act on that capsule's nodes only", "[membrane]") {
  const TriMesh m = make_cubed_sphere(4, 1.0);
  CapsuleSpec soft, stiff;
  soft.membrane.law = stiff.membrane.law = LawType::evans_skalak;
  soft.membrane.G = stiff.membrane.G = 0.1;
  soft.membrane.beta = 10;
  stiff.membrane.beta = 200;
  stiff.membrane.area_discretisation = AreaDiscretisation::node;
  MembraneForces pair({m, m}, {soft, stiff}, 1);
  MembraneForces alone({m}, {stiff}, 1);
  REQUIRE(pair.node_count() == 2 * m.nodes.size());
  REQUIRE(pair.capsule(0).term("nodal_area") == nullptr);
  REQUIRE(pair.capsule(1).term("nodal_area") != nullptr);
  // The second capsule deformed and moved away; its forces and force derivative are those of the
  // same capsule alone.
  const Positions y = jittered(m, 0.03, 8, Vec3(1.1, 0.95, 1.0));
  Positions x = m.nodes;
  for (const Vec3& p : y) x.push_back(p + Vec3(5, 0, 0));
  Positions y_moved = y;
  for (Vec3& p : y_moved) p += Vec3(5, 0, 0);
  std::vector<Vec3> f2, f1, v(x.size(), Vec3(0.1, -0.2, 0.3)), d2, d1;
  pair.forces(x, f2);
  alone.forces(y_moved, f1);
  pair.force_derivative(x, v, d2);
  alone.force_derivative(y_moved, std::vector<Vec3>(v.begin() + long(m.nodes.size()), v.end()), d1);
  double worst = 0, scale = 0, first = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    first = std::max(first, f2[i].norm());  // the first capsule is at rest
    worst = std::max({worst, (f2[m.nodes.size() + i] - f1[i]).norm(), (d2[m.nodes.size() + i] - d1[i]).norm()});
    scale = std::max(scale, f1[i].norm());
  }
  REQUIRE(scale > 0);
  CHECK(first < 1e-10 * scale);
  CHECK(worst < 1e-10 * scale);
}

TEST_CASE("the nodal area term on two threads equals it on one, bit for bit", "[membrane]") {
  const TriMesh m = make_cubed_sphere(6, 1.0);
  NodalAreaDilation one(m, 25.0, 0, 1), two(m, 25.0, 0, 2);
  const Positions x = jittered(m, 0.04, 21, Vec3(1.1, 0.95, 1.0));
  std::vector<Vec3> v(x.size(), Vec3(0.3, 0.1, -0.2));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] *= std::sin(double(i));
  std::vector<Vec3> f1(x.size(), Vec3::Zero()), f2 = f1, d1 = f1, d2 = f1;
  one.add_forces(x, f1);
  two.add_forces(x, f2);
  one.add_force_derivative(x, v, d1);
  two.add_force_derivative(x, v, d2);
  bool same = true;
  for (std::size_t i = 0; i < x.size(); ++i) same = same && f1[i] == f2[i] && d1[i] == d2[i];
  CHECK(same);
}
