#include "sim/reference/linear_theory.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace ghostflow::sim;

TEST_CASE("steady linear-theory deformation matches the closed forms", "[linear_theory]") {
  // Evans-Skalak: D = G (5/4 + 5 (1 + beta) / (8 beta)).
  for (double beta : {1.0, 10.0, 100.0}) {
    const double G = 0.01;
    const LinearTheory lt(0.0, beta / G, 1.0 / G);
    CHECK(lt.steady_taylor_D() == Approx(G * (1.25 + 5 * (1 + beta) / (8 * beta))).epsilon(1e-12));
  }
  // Neo-Hookean with G = eta gd a / Eh: D = 25/4 G.
  MembraneSpec nh;
  nh.G = 0.0125;
  CHECK(LinearTheory(StrainEnergy::from_spec(nh)).steady_taylor_D() == Approx(25.0 / 4 * 0.0125).epsilon(1e-12));
}

TEST_CASE("the integrated D(t) matches the exact two-exponential solution (eqs 29, 32-34)",
          "[linear_theory]") {
  const double G = 0.01, beta = 10;
  const LinearTheory lt(0.0, beta / G, 1.0 / G);
  // Eq 28 matrix and its exact solution x(t) = (I - exp(Mt)) x_ss.
  Eigen::Matrix2d M;
  M << -6 * beta - 20, 12 * beta, 8 * (beta + 1), -16 * beta;
  M /= 35 * G;
  Eigen::EigenSolver<Eigen::Matrix2d> es(M);
  const Eigen::Vector2d xss = -M.inverse() * Eigen::Vector2d(0.5, 0);
  // Time constants of eqs 33-34.
  const double root = std::sqrt(-224 * beta + (10 + 11 * beta) * (10 + 11 * beta));
  const double tau1 = 35 * G / (10 + 11 * beta + root), tau2 = 35 * G / (10 + 11 * beta - root);
  const double l0 = es.eigenvalues()[0].real(), l1 = es.eigenvalues()[1].real();
  CHECK(std::min(-1 / l0, -1 / l1) == Approx(tau1).epsilon(1e-10));
  CHECK(std::max(-1 / l0, -1 / l1) == Approx(tau2).epsilon(1e-10));
  const std::vector<double> times{0.01, 0.05, 0.1, 0.292, 1.0};
  const auto D = lt.taylor_D(times);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Eigen::Matrix2cd V = es.eigenvectors();
    Eigen::Vector2cd e;
    e << std::exp(es.eigenvalues()[0] * times[i]), std::exp(es.eigenvalues()[1] * times[i]);
    const Eigen::Matrix2d expMt = (V * e.asDiagonal() * V.inverse()).real();
    const Eigen::Vector2d x = (Eigen::Matrix2d::Identity() - expMt) * xss;
    CHECK(D[i] == Approx(x.sum()).epsilon(1e-9));
  }
  // By gamma_dot t = 1 (many time constants tau ~ 0.01) the steady state is reached.
  CHECK(D.back() == Approx(lt.steady_taylor_D()).epsilon(1e-8));
}
