// Long validation run (ctest label `long`): area locking. A stiff sphere's membrane in shear turns
// with the flow, at about gamma_dot/2 (32 degrees per unit of gamma_dot t when soft, on this grid);
// with the area modulus on each triangle and K = 3.3e5 eta gamma_dot a it turns at less than
// half that (the triangles lock), on node patches at nearly the free rate (docs/results.md#stability).
#include "sim/run/simulation.hpp"

#include <catch2/catch.hpp>

#include <iostream>

using namespace ghostflow::sim;

namespace {

// Degrees per unit of gamma_dot t that the sphere's membrane turned by gamma_dot t = 0.5.
double membrane_turn_rate(AreaDiscretisation where) {
  Scene sc;
  sc.name = "locking";
  sc.capsule().shape.type = ShapeType::sphere;
  sc.capsule().mesh.n = 18;
  sc.capsule().membrane.law = LawType::evans_skalak;
  sc.capsule().membrane.G = 0.03;
  sc.capsule().membrane.beta = 1e4;
  sc.capsule().membrane.area_discretisation = where;
  sc.domain = DomainSpec{4.0, 32};
  sc.numerics.integrator = Integrator::semi_implicit;
  sc.numerics.threads = 2;
  sc.numerics.planning = FftPlanning::estimate;
  sc.time.dt = 1e-3;
  sc.time.end = 0.5;
  sc.outputs.every = 0.05;
  sc.outputs.series = {Observable::membrane_phase, Observable::area};
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  REQUIRE(r.motion);
  REQUIRE(r.motion->membrane_rotation_deg);
  const double rate = -*r.motion->membrane_rotation_deg / 0.5;
  std::cout << "  " << (where == AreaDiscretisation::node ? "node" : "element") << ": membrane turns at " << rate
            << " deg per unit of gamma_dot t (" << r.wall_s << " s)\n";
  return rate;
}

}  // namespace

TEST_CASE("area locking: a stiff sphere's membrane turns with the flow on node patches, not per triangle",
          "[long][validation][locking]") {
  const double free_rate = 28.65;  // gamma_dot / 2 in degrees
  const double element = membrane_turn_rate(AreaDiscretisation::element);
  const double node = membrane_turn_rate(AreaDiscretisation::node);
  CHECK(element < 0.6 * free_rate);  // measured 14.1
  CHECK(node > 0.9 * free_rate);     // measured 30.3
}
