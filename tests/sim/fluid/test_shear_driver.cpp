#include "sim/fluid/shear_driver.hpp"

#include "sim/fluid/fluid_solver.hpp"

#include <catch2/catch.hpp>

#include <iostream>

using namespace ghostflow::sim;

namespace {
// Least-squares slope of the undisturbed velocity sampled densely (not on grid nodes) over the
// capsule's extent |y - y0| <= 1: the cosine kernel's ripple averages out over whole cells.
double rate_at_capsule(const ShearDriver& d) {
  double sy = 0, su = 0, syy = 0, syu = 0;
  int n = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double y = d.zero_velocity_y() - 1.0 + 2.0 * i / 4000.0;
    const double u = d.velocity_at(Vec3(1.3, y, 2.1));
    sy += y, su += u, syy += y * y, syu += y * u;
    ++n;
  }
  return (n * syu - sy * su) / (n * syy - sy * sy);
}
}  // namespace

TEST_CASE("force planes with FD symbols carry gamma*eta*L/h per unit area and give an exactly linear interior",
          "[driver]") {
  const PeriodicGrid g(32, 4.0);
  const ShearDriver d(Driver::force_planes, g, Symbols::finite_difference, KernelType::cosine, 1.0);
  // Force density on the plane = (force per area) / h = gamma eta N^2 / L.
  CHECK(d.plane_force_density() == Approx(32.0 * 32.0 / 4.0).epsilon(1e-12));
  for (int j = 2; j < g.n - 1; ++j) CHECK(d.profile()[j + 1] - d.profile()[j] == Approx(g.h).epsilon(1e-10));
  // The zero-velocity plane sits half a cell above the box centre.
  CHECK(d.zero_velocity_y() == Approx(0.5 * g.box + 0.5 * g.h).epsilon(1e-12));
}

TEST_CASE("both shear drivers give the requested shear rate at the capsule within 0.5%", "[driver]") {
  const PeriodicGrid g(32, 4.0);
  for (Symbols s : {Symbols::finite_difference, Symbols::spectral})
    for (KernelType k : {KernelType::cosine, KernelType::peskin4})
      for (Driver drv : {Driver::force_planes, Driver::imposed}) {
        const ShearDriver d(drv, g, s, k, 1.0);
        const double rate = rate_at_capsule(d);
        std::cout << "shear rate at capsule: driver " << int(drv) << " symbols " << int(s)
                  << " kernel " << int(k) << " -> " << rate << "\n";
        CHECK(rate == Approx(1.0).epsilon(0.005));
      }
}

TEST_CASE("the cosine kernel's interpolated shear ripples at grid scale (local slopes differ from 1)",
          "[driver]") {
  const PeriodicGrid g(32, 4.0);
  const ShearDriver d(Driver::force_planes, g, Symbols::finite_difference, KernelType::cosine, 1.0);
  double lo = 1e9, hi = -1e9;
  const double y0 = d.zero_velocity_y();
  for (int i = 0; i < 200; ++i) {
    const double y = y0 + g.h * i / 100.0, dy = 1e-5;
    const double slope = (d.velocity_at(Vec3(0, y + dy, 0)) - d.velocity_at(Vec3(0, y - dy, 0))) / (2 * dy);
    lo = std::min(lo, slope), hi = std::max(hi, slope);
  }
  std::cout << "local slopes of the interpolated shear: " << lo << " .. " << hi << "\n";
  CHECK(lo < 0.95);
  CHECK(hi > 1.05);
}

TEST_CASE("Navier-Stokes driven by the force planes develops the same saw-tooth shear", "[driver][ns]") {
  const PeriodicGrid g(16, 4.0);
  const ShearDriver d(Driver::force_planes, g, Symbols::finite_difference, KernelType::cosine, 1.0);
  FluidOptions o;
  o.planning = FftPlanning::estimate;
  o.reynolds = 1.0;
  o.dt = 0.05;
  auto fluid = make_fluid_solver(g, o);
  // From rest: the slowest mode decays as exp(-(2 pi / L)^2 t / Re), e^-15 by t = 6.
  for (int s = 0; s < 120; ++s) {
    fluid->clear_forces();
    d.add_plane_forces(fluid->force(0));
    fluid->solve();
    fluid->advance();
  }
  double worst = 0;
  for (int j = 0; j < g.n; ++j)
    worst = std::max(worst, std::abs(fluid->velocity(0)[g.at(3, j, 5)] - d.profile()[j]));
  INFO("max deviation from the Stokes saw-tooth " << worst);
  CHECK(worst < 1e-4);
}
