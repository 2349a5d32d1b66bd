// Validation (a few seconds, so in the default suite): the immersed boundary's leak under an
// inflated membrane. A 5 %-inflated, stiff neo-Hookean sphere (G = 0.0125) pushes on its contents with
// Delta p = 2 T0 / a, about 13 eta gamma_dot, and loses volume through the kernel's smeared
// membrane; the leak is the method's and falls with the grid spacing (docs/method.md, "The method":
// 0.26 % on 32^3 and 0.10 % on 64^3 by gamma_dot t = 1), while the same sphere stress-free
// barely leaks at all.
#include "sim/run/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace ghostflow::sim;

namespace {

// The relative volume change of the sphere by gamma_dot t = 1.
double volume_change(int grid, double inflation) {
  Scene sc;
  sc.name = "leak";
  sc.capsule().mesh.n = 36;
  sc.capsule().membrane.law = LawType::neo_hookean;
  sc.capsule().membrane.G = 0.0125;
  sc.capsule().membrane.inflation = inflation;
  sc.domain = DomainSpec{4.0, grid};
  sc.numerics.threads = 2;
  sc.numerics.planning = FftPlanning::estimate;
  sc.time.dt = 0.002;
  sc.time.end = 1.0;
  sc.outputs.every = 0.25;
  sc.outputs.series = {Observable::volume};
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  const double change = sink.samples.back().values.at("volume_ratio") - 1;
  std::cout << "  " << grid << "^3, inflation " << inflation << ": volume change " << 100 * change << " % ("
            << r.wall_s << " s)\n";
  return change;
}

}  // namespace

TEST_CASE("an inflated membrane leaks volume through the immersed boundary, less on a finer grid", "[validation]") {
  const double stress_free = volume_change(32, 0.0);
  const double coarse = volume_change(32, 0.05), fine = volume_change(64, 0.05);
  CHECK(coarse < 0);                               // it loses volume, pushed out by the tension
  CHECK(std::abs(coarse) > 5 * std::abs(stress_free));  // the pressure jump drives it
  CHECK(std::abs(fine) < 0.5 * std::abs(coarse));  // halving h at least halves it: first order or better
}
