#include "sim/membrane/elastic_fem.hpp"

#include "force_term_checks.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include <iostream>
#include <random>

using namespace ghostflow::sim;
using ghostflow::test::forces_of;

namespace {
std::vector<std::pair<const char*, StrainEnergy>> laws() {
  return {{"neo_hookean", StrainEnergy(LawType::neo_hookean, 3.0)},
          {"evans_skalak", StrainEnergy(LawType::evans_skalak, 1.0, 10.0)},
          {"skalak", StrainEnergy(LawType::skalak, 1.0, 1.5)},
          {"quadratic", StrainEnergy(LawType::quadratic, 0.0, 2.0, 1.0)}};
}
Positions deformed(const TriMesh& m, double amp, unsigned seed) {
  return ghostflow::test::jittered(m, amp, seed, Vec3(1.2, 0.9, 1.0));
}
}  // namespace

TEST_CASE("nodal forces equal minus the finite-difference gradient of the discrete energy, every law",
          "[membrane]") {
  const TriMesh mesh = make_cubed_sphere(4, 1.0);
  const Positions x = deformed(mesh, 0.03, 3);
  for (auto& [name, law] : laws()) {
    ElasticFem m(mesh, law, 2);
    const auto [worst, scale] = ghostflow::test::force_gradient_mismatch(m, x, 7);
    std::cout << name << ": max |F + dE/dX| = " << worst << " (max |dE/dX| " << scale << ")\n";
    CHECK(worst < 1e-6 * scale);
  }
}

TEST_CASE("net force and net torque of the membrane vanish to round-off", "[membrane]") {
  const TriMesh mesh = make_cubed_sphere(8, 1.0);
  const Positions x = deformed(mesh, 0.05, 11);
  for (auto& [name, law] : laws()) {
    ElasticFem m(mesh, law, 1);
    std::vector<Vec3> F;
    F = forces_of(m, x);
    Vec3 net = Vec3::Zero(), torque = Vec3::Zero();
    double total = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
      net += F[n];
      torque += (x[n] + Vec3(3, -2, 5)).cross(F[n]);  // about an arbitrary point
      total += F[n].norm();
    }
    INFO(name << ": |net force| " << net.norm() << ", |torque| " << torque.norm() << ", sum |F| " << total);
    CHECK(net.norm() < 1e-12 * total);
    CHECK(torque.norm() < 1e-11 * total);
  }
}

TEST_CASE("an undeformed membrane, translated and rotated rigidly, has zero force", "[membrane]") {
  const TriMesh mesh = make_cubed_sphere(8, 1.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  Positions x = mesh.nodes;
  for (auto& p : x) p = R * p + Vec3(10, -4, 2);
  for (auto& [name, law] : laws()) {
    ElasticFem m(mesh, law, 1);
    std::vector<Vec3> F;
    F = forces_of(m, mesh.nodes);
    double at_rest = 0;
    for (const auto& f : F) at_rest = std::max(at_rest, f.norm());
    F = forces_of(m, x);
    double moved = 0;
    for (const auto& f : F) moved = std::max(moved, f.norm());
    INFO(name << ": max |F| at rest " << at_rest << ", after a rigid motion " << moved);
    CHECK(at_rest < 1e-12);
    CHECK(moved < 1e-11);
    for (double J : m.area_ratio()) CHECK(J == Approx(1.0).epsilon(1e-12));
  }
}

TEST_CASE("parallel force evaluation equals the serial one exactly", "[membrane]") {
  const TriMesh mesh = make_cubed_sphere(8, 1.0);
  const Positions x = deformed(mesh, 0.05, 5);
  ElasticFem a(mesh, StrainEnergy(LawType::evans_skalak, 1.0, 50.0), 1);
  ElasticFem b(mesh, StrainEnergy(LawType::evans_skalak, 1.0, 50.0), 2);
  std::vector<Vec3> fa, fb;
  fa = forces_of(a, x);
  fb = forces_of(b, x);
  CHECK(fa == fb);
}

TEST_CASE("the exact force derivative -H v equals the central difference of the forces, every law", "[membrane]") {
  const TriMesh mesh = make_cubed_sphere(6, 1.0);
  const Positions x = deformed(mesh, 0.05, 21);
  std::mt19937 rng(4);
  std::normal_distribution<double> gauss;
  std::vector<Vec3> v(x.size());
  for (auto& p : v) p = Vec3(gauss(rng), gauss(rng), gauss(rng));
  for (auto& [name, law] : laws()) {
    ElasticFem m(mesh, law, 2);
    std::vector<Vec3> exact(x.size(), Vec3::Zero());
    m.add_force_derivative(x, v, exact);
    const double e = 1e-6;
    Positions xp = x, xm = x;
    for (std::size_t n = 0; n < x.size(); ++n) {
      xp[n] += e * v[n];
      xm[n] -= e * v[n];
    }
    const auto fp = forces_of(m, xp), fm = forces_of(m, xm);
    double worst = 0, scale = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
      const Vec3 fd = (fp[n] - fm[n]) / (2 * e);
      worst = std::max(worst, (exact[n] - fd).norm());
      scale = std::max(scale, fd.norm());
    }
    std::cout << name << ": max |dF_exact - dF_fd| = " << worst << " (max |dF| " << scale << ")\n";
    CHECK(worst < 1e-6 * scale);
  }
}

TEST_CASE("the force derivative is the action of a symmetric Hessian: u.(H v) = v.(H u)", "[membrane]") {
  const TriMesh mesh = make_cubed_sphere(6, 1.0);
  const Positions x = deformed(mesh, 0.05, 8);
  std::mt19937 rng(9);
  std::normal_distribution<double> gauss;
  std::vector<Vec3> u(x.size()), v(x.size());
  for (auto& p : u) p = Vec3(gauss(rng), gauss(rng), gauss(rng));
  for (auto& p : v) p = Vec3(gauss(rng), gauss(rng), gauss(rng));
  for (auto& [name, law] : laws()) {
    ElasticFem m(mesh, law, 1);
    std::vector<Vec3> Hu(x.size(), Vec3::Zero()), Hv(x.size(), Vec3::Zero());
    m.add_force_derivative(x, u, Hu);
    m.add_force_derivative(x, v, Hv);
    double vHu = 0, uHv = 0, norm = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
      vHu += v[n].dot(Hu[n]);
      uHv += u[n].dot(Hv[n]);
      norm += std::abs(v[n].dot(Hu[n]));
    }
    INFO(name << ": v.Hu " << vHu << ", u.Hv " << uHv);
    CHECK(std::abs(vHu - uHv) < 1e-12 * norm);
  }
}

TEST_CASE("the assembled Hessian times v is minus the force derivative along v", "[membrane]") {
  const TriMesh mesh = make_cubed_sphere(5, 1.0);
  const Positions x = deformed(mesh, 0.05, 13);
  std::mt19937 rng(2);
  std::normal_distribution<double> gauss;
  Eigen::VectorXd v(3 * x.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = gauss(rng);
  std::vector<Vec3> vv(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) vv[n] = v.segment<3>(3 * n);
  for (auto& [name, law] : laws()) {
    ElasticFem m(mesh, law, 1);
    std::vector<Eigen::Triplet<double>> entries;
    m.add_hessian_entries(x, 1.0, entries);
    Eigen::SparseMatrix<double> H(v.size(), v.size());
    H.setFromTriplets(entries.begin(), entries.end());
    const Eigen::VectorXd Hv = H * v;
    std::vector<Vec3> dF(x.size(), Vec3::Zero());
    m.add_force_derivative(x, vv, dF);
    double worst = 0, scale = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
      worst = std::max(worst, (Hv.segment<3>(3 * n) + dF[n]).norm());
      scale = std::max(scale, dF[n].norm());
    }
    INFO(name << ": max |H v + dF| " << worst << " (max |dF| " << scale << ")");
    CHECK(worst < 1e-12 * scale);
    CHECK((Eigen::MatrixXd(H) - Eigen::MatrixXd(H).transpose()).cwiseAbs().maxCoeff() < 1e-9 * Eigen::MatrixXd(H).cwiseAbs().maxCoeff());
  }
}

TEST_CASE("the force derivative follows the nodes: after a move it is the one of a fresh membrane there", "[membrane]") {
  // The term keeps its linearisation between products at the same x; a product at other nodes
  // must not reuse it.
  const TriMesh mesh = make_cubed_sphere(5, 1.0);
  const Positions x1 = deformed(mesh, 0.05, 13), x2 = deformed(mesh, 0.08, 14);
  std::vector<Vec3> v(x1.size());
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss;
  for (Vec3& e : v) e = Vec3(gauss(rng), gauss(rng), gauss(rng));
  for (auto& [name, law] : laws()) {
    ElasticFem used(mesh, law, 2), fresh(mesh, law, 2);
    std::vector<Vec3> a(x1.size(), Vec3::Zero()), b(x1.size(), Vec3::Zero()), c(x1.size(), Vec3::Zero());
    used.add_force_derivative(x1, v, a);
    used.add_force_derivative(x2, v, b);
    fresh.add_force_derivative(x2, v, c);
    double moved = 0, worst = 0;
    for (std::size_t n = 0; n < x1.size(); ++n) {
      moved = std::max(moved, (a[n] - c[n]).norm());
      worst = std::max(worst, (b[n] - c[n]).norm());
    }
    INFO(name << ": at x2, used vs fresh " << worst << "; x1 vs x2 " << moved);
    CHECK(moved > 1e-3 * worst + 1e-8);  // the two points differ, so the test can tell
    CHECK(worst == 0.0);
    // Back at x1 (re-linearised), then once more there (kept): both equal the first product.
    std::vector<Vec3> back(x1.size(), Vec3::Zero()), again(x1.size(), Vec3::Zero());
    used.add_force_derivative(x1, v, back);
    used.add_force_derivative(x1, v, again);
    bool same = true;
    for (std::size_t n = 0; n < x1.size(); ++n) same = same && back[n] == a[n] && again[n] == a[n];
    CHECK(same);
  }
}
