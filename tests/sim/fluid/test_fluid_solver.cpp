#include "sim/fluid/fluid_solver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace ghostflow::sim;

namespace {

FluidOptions stokes(Symbols s) {
  FluidOptions o;
  o.symbols = s;
  o.planning = FftPlanning::estimate;
  o.threads = 2;
  return o;
}

template <class F>
void fill(const PeriodicGrid& g, double* a, F f) {
  for (int i = 0; i < g.n; ++i)
    for (int j = 0; j < g.n; ++j)
      for (int k = 0; k < g.n; ++k) a[g.at(i, j, k)] = f(i * g.h, j * g.h, k * g.h);
}

// Max error of u_z for the forcing f = (0, 0, sin(2 pi x / L) cos(2 pi y / L)) against the
// continuous solution f / |k|^2.
double sinusoid_error(Symbols s, int n) {
  const PeriodicGrid g(n, 2.0);
  auto fluid = make_fluid_solver(g, stokes(s));
  fluid->clear_forces();
  const double k = 2 * M_PI / g.box;
  auto f = [&](double x, double y, double) { return std::sin(k * x) * std::cos(k * y); };
  fill(g, fluid->force(2), f);
  fluid->solve();
  double err = 0, ref = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int kk = 0; kk < n; ++kk) {
        const double exact = f(i * g.h, j * g.h, 0) / (2 * k * k);
        err = std::max(err, std::abs(fluid->velocity(2)[g.at(i, j, kk)] - exact));
        ref = std::max(ref, std::abs(exact));
        err = std::max(err, std::abs(fluid->velocity(0)[g.at(i, j, kk)]));
      }
  return err / ref;
}

}  // namespace

TEST_CASE("spectral Stokes reproduces the analytic sinusoidal solution to round-off", "[fluid]") {
  const double e = sinusoid_error(Symbols::spectral, 16);
  std::cout << "spectral Stokes relative error: " << e << "\n";
  CHECK(e < 1e-13);
}

TEST_CASE("finite-difference Stokes converges at second order to the analytic solution", "[fluid]") {
  const double e16 = sinusoid_error(Symbols::finite_difference, 16);
  const double e32 = sinusoid_error(Symbols::finite_difference, 32);
  std::cout << "FD Stokes relative error: N=16 " << e16 << ", N=32 " << e32 << ", ratio "
            << e16 / e32 << "\n";
  CHECK(e16 / e32 == Approx(4.0).epsilon(0.05));
}

TEST_CASE("a pure-gradient force produces no flow (pressure absorbs it)", "[fluid]") {
  for (Symbols s : {Symbols::spectral, Symbols::finite_difference}) {
    const PeriodicGrid g(16, 3.0);
    auto fluid = make_fluid_solver(g, stokes(s));
    fluid->clear_forces();
    const double k = 2 * M_PI / g.box;
    // f = grad(cos(kx) cos(ky)) with the solver's own discrete gradient would vanish exactly;
    // for the spectral symbol the continuous gradient is the discrete one.
    fill(g, fluid->force(0), [&](double x, double y, double) { return -k * std::sin(k * x) * std::cos(k * y); });
    fill(g, fluid->force(1), [&](double x, double y, double) { return -k * std::cos(k * x) * std::sin(k * y); });
    fluid->solve();
    double umax = 0;
    for (int c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < g.real_size(); ++i)
        if (int(i % g.nz_pad) < g.n) umax = std::max(umax, std::abs(fluid->velocity(c)[i]));
    INFO("max |u| = " << umax);
    if (s == Symbols::spectral) CHECK(umax < 1e-13);
    else CHECK(umax < 0.05 * k);  // FD gradient differs from the continuous one at O(h^2)
  }
}

TEST_CASE("the finite-difference solution is discretely divergence-free", "[fluid]") {
  const PeriodicGrid g(16, 4.0);
  auto fluid = make_fluid_solver(g, stokes(Symbols::finite_difference));
  fluid->clear_forces();
  unsigned seed = 1;
  for (int c = 0; c < 3; ++c)
    fill(g, fluid->force(c), [&](double, double, double) {
      seed = seed * 1103515245u + 12345u;
      return double(seed % 1000) / 500.0 - 1.0;
    });
  fluid->solve();
  double div = 0, umax = 0;
  for (int i = 0; i < g.n; ++i)
    for (int j = 0; j < g.n; ++j)
      for (int k = 0; k < g.n; ++k) {
        auto u = [&](int c, int a, int b, int d) { return fluid->velocity(c)[g.at(g.wrap(a), g.wrap(b), g.wrap(d))]; };
        const double d = (u(0, i + 1, j, k) - u(0, i - 1, j, k) + u(1, i, j + 1, k) - u(1, i, j - 1, k) +
                          u(2, i, j, k + 1) - u(2, i, j, k - 1)) / (2 * g.h);
        div = std::max(div, std::abs(d));
        umax = std::max(umax, std::abs(u(0, i, j, k)));
      }
  std::cout << "max central-difference divergence " << div << " (max |u| " << umax << ")\n";
  CHECK(div < 1e-12 * std::max(1.0, umax / g.h));
}

namespace {
// Amplitude of a 2D Taylor-Green vortex after `steps` Navier-Stokes steps, relative to the start.
double taylor_green_amplitude(Symbols s, int n, double re, double dt, int steps) {
  const PeriodicGrid g(n, 2 * M_PI);
  FluidOptions o = stokes(s);
  o.reynolds = re;
  o.dt = dt;
  auto fluid = make_fluid_solver(g, o);
  fluid->set_initial_velocity([&](int c, int i, int j, int) {
    const double x = i * g.h, y = j * g.h;
    if (c == 0) return std::sin(x) * std::cos(y);
    if (c == 1) return -std::cos(x) * std::sin(y);
    return 0.0;
  });
  for (int k = 0; k < steps; ++k) {
    fluid->clear_forces();
    fluid->solve();
    fluid->advance();  // solve() alone leaves the state where it was
  }
  // Amplitude from the node where sin x cos y peaks: x = pi/2, y = 0.
  return fluid->velocity(0)[g.at(n / 4, 0, 0)];
}
}  // namespace

TEST_CASE("unsteady Navier-Stokes decays a Taylor-Green vortex at the analytic rate", "[fluid][ns]") {
  const double re = 1.0, dt = 0.01;
  const int steps = 50;
  const double t = dt * steps;
  const double exact = std::exp(-2.0 * t / re);  // |k|^2 = 2, advection is a pure gradient
  const double spectral = taylor_green_amplitude(Symbols::spectral, 16, re, dt, steps);
  const double fd = taylor_green_amplitude(Symbols::finite_difference, 32, re, dt, steps);
  const double h = 2 * M_PI / 32;
  const double fd_rate = 2.0 * std::pow(2.0 * std::sin(h / 2) / h, 2);  // the FD Laplacian symbol
  std::cout << "Taylor-Green amplitude at t=" << t << ": exact " << exact << ", spectral "
            << spectral << " (rel " << std::abs(spectral / exact - 1) << "), FD " << fd << " (rel "
            << std::abs(fd / exact - 1) << ")\n";
  // Crank-Nicolson: O(dt^2) ~ 1e-5 here.
  CHECK(spectral == Approx(exact).epsilon(1e-4));
  CHECK(fd == Approx(std::exp(-fd_rate * t / re)).epsilon(1e-4));
  CHECK(fd == Approx(exact).epsilon(0.01));  // second order in h: rate error h^2/12 ~ 0.3 %
}

TEST_CASE("a Stokes solver holds forces and velocity and no history, Navier-Stokes holds its state", "[fluid]") {
  const PeriodicGrid g(16, 4.0);
  auto st = make_fluid_solver(g, stokes(Symbols::finite_difference));
  FluidOptions o = stokes(Symbols::finite_difference);
  o.reynolds = 0.1;
  o.dt = 0.01;
  auto ns = make_fluid_solver(g, o);
  CHECK(st->bytes() == long(6 * g.real_size() * sizeof(double)));  // 3 force + 3 velocity fields
  CHECK(ns->bytes() > 2 * st->bytes());
}

TEST_CASE("the Stokes solver keeps its force arrays through the solve", "[fluid]") {
  const PeriodicGrid g(16, 4.0);
  auto fluid = make_fluid_solver(g, stokes(Symbols::finite_difference));
  REQUIRE(fluid->forces_survive_solve());
  fluid->clear_forces();
  fluid->force(1)[g.at(3, 4, 5)] = 2.0;
  fluid->solve();
  CHECK(fluid->force(1)[g.at(3, 4, 5)] == 2.0);
  CHECK(std::abs(fluid->velocity(1)[g.at(3, 4, 5)]) > 0.0);
}

TEST_CASE("a Navier-Stokes solve leaves the state alone until advance(): solving twice gives the same field", "[fluid]") {
  const PeriodicGrid g(16, 2 * M_PI);
  FluidOptions o;
  o.planning = FftPlanning::estimate;
  o.reynolds = 1.0;
  o.dt = 0.05;
  auto fluid = make_fluid_solver(g, o);
  fluid->set_initial_velocity([&](int c, int i, int j, int) {
    return c == 0 ? std::sin(i * g.h) * std::cos(j * g.h) : c == 1 ? -std::cos(i * g.h) * std::sin(j * g.h) : 0.0;
  });
  const std::size_t probe = g.at(4, 1, 3);
  fluid->clear_forces();
  fluid->solve();
  const double once = fluid->velocity(0)[probe];
  fluid->clear_forces();
  fluid->solve();
  CHECK(fluid->velocity(0)[probe] == once);  // the same state, the same end-of-step velocity
  fluid->advance();
  CHECK(fluid->velocity(0)[probe] == once);  // now the state
  fluid->clear_forces();
  fluid->solve();
  CHECK(std::abs(fluid->velocity(0)[probe]) < std::abs(once));  // one more step of viscous decay
}
