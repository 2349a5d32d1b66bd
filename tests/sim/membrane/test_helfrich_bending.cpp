// Helfrich bending in Julicher's edge form (common/sim/membrane/helfrich_bending.*): the forces are the exact
// derivative of the discrete energy, conserve momentum and angular momentum, and a sphere's energy
// approaches 8 pi kappa as the mesh is refined.
#include "sim/membrane/helfrich_bending.hpp"

#include "force_term_checks.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace ghostflow::sim;
using ghostflow::test::forces_of;

namespace {

constexpr double pi = std::numbers::pi;

Positions wobbled(const TriMesh& m, double amp, unsigned seed) {
  return ghostflow::test::jittered(m, amp, seed, Vec3(1.3, 0.8, 1.0));
}

}  // namespace

TEST_CASE("bending forces equal minus the finite-difference gradient of the discrete energy", "[bending]") {
  const TriMesh mesh = make_cubed_sphere(5, 1.0);
  const Positions x = wobbled(mesh, 0.02, 7);
  for (const double c0 : {0.0, 1.5, -2.0}) {
    HelfrichBending b(mesh, {0.7, c0}, 2);
    const auto [worst, scale] = ghostflow::test::force_gradient_mismatch(b, x, 3);
    std::cout << "bending c0 = " << c0 << ": max |F + dE/dX| = " << worst << " (max |dE/dX| " << scale << ")\n";
    CHECK(worst < 1e-6 * scale);
  }
}

TEST_CASE("bending forces have no net force or torque, and a rigid motion changes nothing", "[bending]") {
  const TriMesh mesh = make_cubed_sphere(8, 1.0);
  const Positions x = wobbled(mesh, 0.03, 3);
  HelfrichBending b(mesh, {1.0, 0.8}, 1);
  const auto F = forces_of(b, x);
  Vec3 net = Vec3::Zero(), torque = Vec3::Zero();
  double total = 0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    net += F[n];
    torque += (x[n] + Vec3(-2, 4, 1)).cross(F[n]);
    total += F[n].norm();
  }
  INFO("|net| " << net.norm() << ", |torque| " << torque.norm() << ", sum |F| " << total);
  CHECK(net.norm() < 1e-12 * total);
  CHECK(torque.norm() < 1e-11 * total);

  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Vec3(-1, 2, 0.5).normalized()).toRotationMatrix();
  Positions moved = x;
  for (auto& p : moved) p = R * p + Vec3(7, -3, 2);
  CHECK(b.energy(moved) == Approx(b.energy(x)).epsilon(1e-12));
  const auto Fm = forces_of(b, moved);
  double worst = 0;
  for (std::size_t n = 0; n < x.size(); ++n) worst = std::max(worst, (Fm[n] - R * F[n]).norm());
  CHECK(worst < 1e-10 * total);
}

TEST_CASE("a sphere's bending energy is 8 pi kappa within 1 % at n = 36, converging with n", "[bending]") {
  const double kappa = 0.3;
  double previous = 1e300;
  for (const int n : {6, 12, 24, 36, 48}) {
    const TriMesh mesh = make_cubed_sphere(n, 1.7);  // any radius: the energy is scale-free
    HelfrichBending b(mesh, {kappa, 0.0}, 2);
    const double rel = b.energy(mesh.nodes) / (8 * pi * kappa) - 1;
    std::cout << "sphere, cubed mesh n = " << n << ": E / (8 pi kappa) - 1 = " << rel << "\n";
    CHECK(std::abs(rel) < previous);  // converges monotonically on this family
    previous = std::abs(rel);
    if (n == 36) CHECK(std::abs(rel) < 0.01);
  }
}

TEST_CASE("on a sphere of radius R the dihedral angles are positive and 2H is close to 2/R", "[bending]") {
  const double R = 0.8;
  const TriMesh mesh = make_cubed_sphere(24, R);
  HelfrichBending b(mesh, {1.0, 0.0}, 1);
  const auto twoH = b.mean_curvature_2H(mesh.nodes);
  double lo = 1e300, hi = -1e300;
  for (double v : twoH) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  std::cout << "2H on a sphere of R = 0.8 (2/R = 2.5), n = 24: " << lo << " .. " << hi << "\n";
  CHECK(lo > 0.9 * 2 / R);
  CHECK(hi < 1.1 * 2 / R);
  // A spontaneous curvature equal to the sphere's 2H makes it nearly free of bending energy.
  HelfrichBending matched(mesh, {1.0, 2 / R}, 1);
  CHECK(matched.energy(mesh.nodes) < 0.01 * b.energy(mesh.nodes));
}

TEST_CASE("an open or inconsistently oriented mesh is refused", "[bending]") {
  TriMesh mesh = make_cubed_sphere(3, 1.0);
  TriMesh open = mesh;
  open.tris.pop_back();
  CHECK_THROWS(HelfrichBending(open, {1.0, 0.0}));
  TriMesh flipped = mesh;
  std::swap(flipped.tris[0][1], flipped.tris[0][2]);
  CHECK_THROWS(HelfrichBending(flipped, {1.0, 0.0}));
}

TEST_CASE("kb is kappa/(M a^2): in flow units kappa = kb / G", "[bending]") {
  MembraneSpec m;
  m.G = 0.05;
  m.bending = {0.004, 1.2};
  const BendingModulus b = bending_in_flow_units(m);
  CHECK(b.kappa == Approx(0.08));
  CHECK(b.c0 == 1.2);
}

TEST_CASE("an exact sphere is close to bending equilibrium: the force stays bounded as the mesh is refined", "[bending]") {
  // In the continuum the Helfrich force on a sphere with c0 = 0 vanishes. A discretisation whose
  // pointwise curvature is inconsistent shows it here: its force grows with n (the edge form of
  // Julicher reaches 4,800 kappa/R^3 per unit area at n = 36 on these meshes).
  double previous_rms = 1e300;
  for (const int n : {6, 12, 24, 36}) {
    const TriMesh mesh = make_cubed_sphere(n, 1.0);
    HelfrichBending b(mesh, {1.0, 0.0}, 2);
    const auto F = forces_of(b, mesh.nodes);
    std::vector<double> area(mesh.nodes.size(), 0.0);
    for (const auto& t : mesh.tris) {
      const double a = 0.5 * (mesh.nodes[t[1]] - mesh.nodes[t[0]]).cross(mesh.nodes[t[2]] - mesh.nodes[t[0]]).norm();
      for (int v = 0; v < 3; ++v) area[t[v]] += a / 3;
    }
    double max_density = 0, sum2 = 0;
    for (std::size_t i = 0; i < F.size(); ++i) {
      const double d = F[i].norm() / area[i];
      max_density = std::max(max_density, d);
      sum2 += d * d;
    }
    const double rms = std::sqrt(sum2 / double(F.size()));
    std::cout << "sphere n = " << n << ": bending force per area, max " << max_density << ", rms " << rms
              << " (kappa/R^3 = 1)\n";
    CHECK(max_density < 1.0);
    CHECK(rms < previous_rms);
    previous_rms = rms;
  }
}
