// The semi-implicit step: exact on a linear stiff system, honest when its solve fails, consistent
// with the explicit step where both run, and stable far past the explicit limit on the stiff
// membrane the explicit step cannot run.
#include "sim/time/semi_implicit.hpp"

#include "sim/run/simulation.hpp"
#include "sim/time/stiff_solve.hpp"
#include "sim/time/stable_dt_estimate.hpp"
#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <limits>

using namespace ghostflow::sim;

namespace {

// u(x) = -k .* x component-wise: a linear field whose stiffness spans five decades, with the
// exact linearisation S dF v = -k .* v.
class LinearDecay final : public VelocityField {
 public:
  explicit LinearDecay(std::vector<Vec3> k) : k_(std::move(k)) {}
  void velocity(const Positions& x, std::vector<Vec3>& u, std::vector<Vec3>& u_mem) override {
    u.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) u[i] = -k_[i].cwiseProduct(x[i]);
    u_mem = u;
  }
  void linear_response(const Positions&, const std::vector<Vec3>& v, std::vector<Vec3>& out) override {
    out.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = -k_[i].cwiseProduct(v[i]);
  }
  int end_steps = 0;
  void end_step() override { ++end_steps; }

 private:
  std::vector<Vec3> k_;
};

std::vector<Vec3> stiffness(std::size_t n) {
  std::vector<Vec3> k(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) k[i][c] = std::pow(10.0, 5.0 * double(3 * i + c) / double(3 * n - 1));
  return k;
}

}  // namespace

TEST_CASE("the semi-implicit step solves the linearly implicit Euler system of a stiff linear field", "[integrator]") {
  const std::size_t n = 20;
  const auto k = stiffness(n);
  LinearDecay field(k);
  Positions x(n, Vec3(1, -2, 0.5));
  const Positions x0 = x;
  SemiImplicitEuler step(1e-10, 200);
  const double dt = 0.01;  // dt k up to 1e3: forward Euler would blow up by a factor 1e3 a step
  step.begin_step(field, x);
  step.end_step(field, x, dt);
  const auto solve = step.last_solve();
  REQUIRE(solve);
  CHECK(solve->converged);
  CHECK(solve->iterations > 1);
  CHECK(solve->residual < 2e-10);
  CHECK(field.end_steps == 1);
  // A = I + dt K has no singular value below 1, so the error in dX is at most the residual
  // |b - A dX| <= residual * |b|, with b = dt u(x0).
  double error2 = 0, b2 = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      error2 += std::pow(x[i][c] - x0[i][c] / (1 + dt * k[i][c]), 2);
      b2 += std::pow(dt * k[i][c] * x0[i][c], 2);
    }
  CHECK(std::sqrt(error2) <= solve->residual * std::sqrt(b2) * (1 + 1e-6));
  // And far from what forward Euler would do to the stiffest component (1 - dt k = -999).
  CHECK(std::abs(x[n - 1][2]) < std::abs(x0[n - 1][2]) * 1e-2);
}

TEST_CASE("a solve warm-started from the last step's solution needs fewer iterations for the same residual",
          "[integrator]") {
  const std::size_t n = 20;
  LinearDecay field(stiffness(n));
  Positions x(n, Vec3(1, -2, 0.5));
  std::vector<Vec3> b(n), cold, warm;
  for (std::size_t i = 0; i < n; ++i) b[i] = Vec3(1.0 + 0.1 * double(i), -1.0, 0.5);
  const double tol = 1e-8;
  const LinearSolveReport from_zero = solve_stiff_system(field, x, 0.01, b, tol, 200, cold);
  REQUIRE(from_zero.converged);
  // The next step's right-hand side, moved by 1 %: last step's solution is a first guess within
  // about 1 % of the new one.
  for (auto& v : b) v *= 1.01;
  warm = cold;
  std::vector<Vec3> again;  // and the same system from zero, for the count
  const LinearSolveReport warmed = solve_stiff_system(field, x, 0.01, b, tol, 200, warm);
  const LinearSolveReport cold_again = solve_stiff_system(field, x, 0.01, b, tol, 200, again);
  CHECK(warmed.converged);
  CHECK(warmed.residual <= 2 * tol);  // the criterion is still against |b|
  CHECK(warmed.iterations < cold_again.iterations);
  for (std::size_t i = 0; i < n; ++i) CHECK((warm[i] - again[i]).norm() <= 1e-6 * again[i].norm() + 1e-12);
  // The exact solution as a guess: nothing left to iterate.
  std::vector<Vec3> exact = warm;
  CHECK(solve_stiff_system(field, x, 0.01, b, 1e-6, 200, exact).iterations == 1);  // the guess's residual only
}

TEST_CASE("ros2 takes the Rosenbrock step of a stiff linear field and damps its stiffest modes", "[integrator]") {
  const std::size_t n = 20;
  const auto k = stiffness(n);
  LinearDecay field(k);
  Positions x(n, Vec3(1, -2, 0.5));
  const Positions x0 = x;
  Rosenbrock2 step(1e-12, 300);
  const double dt = 0.01, gamma = 1 + 1 / std::sqrt(2.0);
  step.begin_step(field, x);
  step.end_step(field, x, dt);
  REQUIRE(step.last_solve());
  CHECK(step.last_solve()->converged);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      // The two stages for y' = -k y, written out per component.
      const double y = x0[i][c], lambda = -k[i][c];
      const double k1 = lambda * y / (1 - gamma * dt * lambda);
      const double k2 = (lambda * (y + dt * k1) - 2 * k1) / (1 - gamma * dt * lambda);
      CHECK(x[i][c] == Approx(y + dt * (1.5 * k1 + 0.5 * k2)).margin(1e-9));
    }
  // L-stable: the stiffest component (dt k = 1000) nearly vanishes; the softest (z = -dt k = -0.01)
  // follows exp(z) with a third-order local error, C |z|^3 with C about 1.3 for this gamma.
  CHECK(std::abs(x[n - 1][2]) < 1e-2 * std::abs(x0[n - 1][2]));
  const double z = dt * k[0][0];
  CHECK(std::abs(x[0][0] - x0[0][0] * std::exp(-z)) < 2 * z * z * z * std::abs(x0[0][0]));
}

TEST_CASE("a semi-implicit step whose solve misses its tolerance is not taken and says so", "[integrator]") {
  const std::size_t n = 20;
  LinearDecay field(stiffness(n));
  Positions x(n, Vec3(1, 1, 1));
  const Positions x0 = x;
  SemiImplicitEuler step(1e-10, 2);  // two iterations cannot resolve sixty distinct eigenvalues
  step.begin_step(field, x);
  step.end_step(field, x, 0.01);
  const auto solve = step.last_solve();
  REQUIRE(solve);
  CHECK_FALSE(solve->converged);
  CHECK(solve->residual > 2e-10);
  CHECK(x == x0);
  CHECK(field.end_steps == 0);
}

namespace {

Scene stiff_sphere(Integrator integrator, double beta, double dt, double end) {
  Scene sc = ghostflow::test::sphere_scene(LawType::evans_skalak, 0.03, 16, dt, end);
  sc.capsule().mesh.n = 8;
  sc.capsule().membrane.beta = beta;
  sc.numerics.integrator = integrator;
  sc.outputs.every = dt;
  sc.outputs.series = {Observable::taylor, Observable::area, Observable::volume};
  return sc;
}

}  // namespace

TEST_CASE("at a stable dt the semi-implicit and explicit steps agree to first order in dt", "[integrator][simulation]") {
  const double dt_max = estimate_stable_dt(stiff_sphere(Integrator::euler, 100, 1e-3, 0.01)).dt_max;
  const double dt = 0.5 * dt_max, end = 40 * dt;
  MemorySink explicit_sink, implicit_sink;
  const RunSummary e = run_simulation(stiff_sphere(Integrator::euler, 100, dt, end), explicit_sink);
  const RunSummary s = run_simulation(stiff_sphere(Integrator::semi_implicit, 100, dt, end), implicit_sink);
  REQUIRE(e.status == RunSummary::Status::succeeded);
  REQUIRE(s.status == RunSummary::Status::succeeded);
  REQUIRE(s.implicit);
  CHECK(s.implicit->solves == s.steps);
  CHECK(s.implicit->residual_max <= 2 * s.implicit->tolerance);
  CHECK_FALSE(e.implicit);
  const double De = explicit_sink.samples.back().values.at("taylor_D");
  const double Ds = implicit_sink.samples.back().values.at("taylor_D");
  std::cout << "beta 100 at dt = " << dt << " (half the explicit limit), gd t = " << end << ": D explicit " << De
            << ", semi-implicit " << Ds << ", " << s.implicit->iterations_mean() << " GMRES iterations a step\n";
  // Both are first order; they differ by O(dt) of the deformation D(t) - D(0), itself O(end).
  const double D0 = implicit_sink.samples.front().values.at("taylor_D");
  CHECK(std::abs(Ds - De) < 0.05 * std::abs(De - D0));
}

TEST_CASE("ros2 is second order: at four times the step it stays closer to rk2 than semi_implicit", "[integrator][simulation]") {
  const double dt_max = estimate_stable_dt(stiff_sphere(Integrator::euler, 100, 1e-3, 0.01)).dt_max;
  const double dt = 0.5 * dt_max, end = 40 * dt;
  MemorySink rk2_sink, euler_sink, ros2_sink;
  REQUIRE(run_simulation(stiff_sphere(Integrator::rk2, 100, dt, end), rk2_sink).status == RunSummary::Status::succeeded);
  REQUIRE(run_simulation(stiff_sphere(Integrator::semi_implicit, 100, dt, end), euler_sink).status ==
          RunSummary::Status::succeeded);
  const RunSummary r = run_simulation(stiff_sphere(Integrator::ros2, 100, 4 * dt, end), ros2_sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  REQUIRE(r.implicit);
  CHECK(r.implicit->solves == 2 * r.steps);
  const double D_rk2 = rk2_sink.samples.back().values.at("taylor_D");
  const double D_euler = euler_sink.samples.back().values.at("taylor_D");
  const double D_ros2 = ros2_sink.samples.back().values.at("taylor_D");
  std::cout << "beta 100 sphere, gd t = " << end << ": D rk2 (dt " << dt << ") " << D_rk2 << ", semi_implicit (same dt) "
            << D_euler << ", ros2 (4 dt) " << D_ros2 << "\n";
  CHECK(std::abs(D_ros2 - D_rk2) < std::abs(D_euler - D_rk2));
}

TEST_CASE("the real red-cell area modulus runs semi-implicitly at 100x the explicit limit", "[integrator][simulation]") {
  const double beta = 8.3e4;
  const double dt_max = estimate_stable_dt(stiff_sphere(Integrator::euler, beta, 1e-3, 0.01)).dt_max;
  const double dt = 100 * dt_max, end = 20 * dt;
  MemorySink explicit_sink, implicit_sink;
  const RunSummary e = run_simulation(stiff_sphere(Integrator::euler, beta, dt, end), explicit_sink);
  const RunSummary s = run_simulation(stiff_sphere(Integrator::semi_implicit, beta, dt, end), implicit_sink);
  std::cout << "beta 8.3e4, dt = " << dt << " = 100 x the explicit limit: explicit " << e.error_message
            << "; semi-implicit " << (s.implicit ? s.implicit->iterations_mean() : 0) << " iterations a step\n";
  CHECK(e.status == RunSummary::Status::failed);
  REQUIRE(s.status == RunSummary::Status::succeeded);
  CHECK(s.steps == 20);
  for (const auto& smp : implicit_sink.samples) {
    // Area and volume both held: a sphere at this modulus can hardly deform.
    CHECK(std::abs(smp.values.at("area_ratio") - 1) < 1e-4);
    CHECK(std::abs(smp.values.at("volume_ratio") - 1) < 1e-3);
    for (const auto& [name, v] : smp.values) CHECK(std::isfinite(v));
  }
}

TEST_CASE("the residual a solve reports is the true one, with and without a first guess and across a restart",
          "[integrator]") {
  // 300 unknowns whose stiffness spans five decades: GMRES needs more than its 100-vector basis,
  // so it restarts.
  const std::size_t n = 100;
  LinearDecay field(stiffness(n));
  Positions x(n, Vec3(1, -2, 0.5));
  std::vector<Vec3> b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = Vec3(1.0 + 0.1 * double(i), -1.0, std::sin(double(i)));
  const double c = 0.01, tol = 2e-8;
  const auto true_residual = [&](const std::vector<Vec3>& k) {
    std::vector<Vec3> Jk;
    field.linear_response(x, k, Jk);
    double r2 = 0, b2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      r2 += (b[i] - (k[i] - c * Jk[i])).squaredNorm();
      b2 += b[i].squaredNorm();
    }
    return std::sqrt(r2 / b2);
  };
  std::vector<Vec3> cold;
  const LinearSolveReport from_zero = solve_stiff_system(field, x, c, b, tol, 2000, cold);
  REQUIRE(from_zero.converged);
  REQUIRE(from_zero.iterations > 100);  // it restarted
  CHECK(true_residual(cold) == Approx(from_zero.residual).epsilon(0.01));
  CHECK(true_residual(cold) <= tol * 1.01);

  std::vector<Vec3> warm = cold;
  for (auto& v : warm) v *= 0.98;  // a guess 2 % off
  const LinearSolveReport warmed = solve_stiff_system(field, x, c, b, tol, 2000, warm);
  REQUIRE(warmed.converged);
  CHECK(true_residual(warm) == Approx(warmed.residual).epsilon(0.01));
}

TEST_CASE("a solve with a non-finite right-hand side or no iterations to spend does not claim convergence",
          "[integrator]") {
  const std::size_t n = 20;
  LinearDecay field(stiffness(n));
  Positions x(n, Vec3(1, -2, 0.5));
  std::vector<Vec3> b(n, Vec3(1, 1, 1)), k;
  const LinearSolveReport none = solve_stiff_system(field, x, 0.01, b, 1e-8, 0, k);
  CHECK_FALSE(none.converged);
  CHECK(none.iterations <= 1);
  b[3].y() = std::numeric_limits<double>::quiet_NaN();
  k.clear();
  const LinearSolveReport nan = solve_stiff_system(field, x, 0.01, b, 1e-4, 100, k);
  CHECK_FALSE(nan.converged);
  CHECK(nan.iterations == 0);  // nothing spent on it
  CHECK(std::isnan(nan.residual));
}
