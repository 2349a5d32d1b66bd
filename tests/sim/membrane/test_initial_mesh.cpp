// Where the capsules start and what their membranes rest in: an uninflated capsule rests in its
// initial shape; an inflated one in that shape shrunk about its centroid, so that the run starts
// under the isotropic tension of the law at the stretch 1 + inflation, exactly (a uniformly
// scaled flat triangle has the stretch in both directions).
#include "sim/membrane/initial_mesh.hpp"

#include "sim/coupling/coupled_system.hpp"
#include "sim/membrane/geometry.hpp"
#include "sim/run/simulation.hpp"

#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace ghostflow::sim;

namespace {

// Eq 22's neo-Hookean energy per rest area at equal principal stretches s, in units of Eh, and
// its derivative in s.
double W(double s) { return (2 * s * s + std::pow(s, -4) - 3) / 6; }
double dW(double s) { return (4 * s - 4 * std::pow(s, -5)) / 6; }

Scene inflated_sphere(double inflation) {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.002, 0.1);
  sc.capsule().mesh.n = 12;
  sc.capsule().membrane.inflation = inflation;
  return sc;
}

}  // namespace

TEST_CASE("an uninflated capsule rests in its initial shape, an inflated one in it shrunk about its centroid", "[mesh]") {
  const Scene plain = inflated_sphere(0.0);
  const auto initial = build_capsule_meshes(plain);
  CHECK(rest_shapes(plain, initial)[0].nodes == initial[0].nodes);
  const Scene inflated = inflated_sphere(0.05);
  const auto rest = rest_shapes(inflated, initial);
  const Vec3 c0 = volume_centroid(initial[0].nodes, initial[0].tris), c1 = volume_centroid(rest[0].nodes, rest[0].tris);
  CHECK((c1 - c0).norm() < 1e-12);
  CHECK(enclosed_volume(rest[0].nodes, rest[0].tris) ==
        Approx(enclosed_volume(initial[0].nodes, initial[0].tris) / std::pow(1.05, 3)).epsilon(1e-12));
  CHECK(rest[0].tris == initial[0].tris);
}

TEST_CASE("an inflated membrane starts with the law's energy and tension at its stretch, pulling inward", "[mesh][simulation]") {
  const double alpha = 0.05, s = 1 + alpha;
  const Scene sc = inflated_sphere(alpha);
  const auto meshes = build_capsule_meshes(sc);
  WorkCounters work;
  CoupledSystem sys(sc, meshes, work);
  const Positions& x = meshes[0].nodes;
  const double Eh = 1 / sc.capsule().membrane.G;  // the law's modulus in units of eta gamma_dot a
  const double A_rest = sys.membrane().capsule(0).reference_area();
  CHECK(A_rest == Approx(surface_area(x, meshes[0].tris) / (s * s)).epsilon(1e-12));
  CHECK(sys.membrane().energy(x) == Approx(Eh * W(s) * A_rest).epsilon(1e-10));
  // The tension pulls every node toward the centre, and its virial is -s dE/ds of the scaled mesh.
  std::vector<Vec3> f;
  sys.membrane().forces(x, f);
  const Vec3 c = volume_centroid(x, meshes[0].tris);
  double virial = 0;
  int outward = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    virial += f[i].dot(x[i] - c);
    if (f[i].dot(x[i] - c) >= 0) ++outward;
  }
  CHECK(outward == 0);
  CHECK(virial == Approx(-s * Eh * dW(s) * A_rest).epsilon(1e-10));
  // Uninflated, the same sphere starts stress-free.
  const Scene plain = inflated_sphere(0.0);
  CoupledSystem rest_sys(plain, meshes, work);
  CHECK(rest_sys.membrane().energy(x) == Approx(0).margin(1e-12));
}

TEST_CASE("an inflated capsule in shear deforms less than the same capsule stress-free", "[simulation]") {
  Scene plain = inflated_sphere(0.0), inflated = inflated_sphere(0.05);
  for (Scene* sc : {&plain, &inflated}) {
    sc->time.end = 0.5;
    sc->outputs.every = 0.1;
  }
  MemorySink a, b;
  REQUIRE(run_simulation(plain, a).status == RunSummary::Status::succeeded);
  REQUIRE(run_simulation(inflated, b).status == RunSummary::Status::succeeded);
  const double D0 = a.samples.back().values.at("taylor_D"), D1 = b.samples.back().values.at("taylor_D");
  std::cout << "D(0.5) stress-free " << D0 << ", inflated by 5 % " << D1 << "\n";
  CHECK(D1 < 0.9 * D0);  // the prestress stiffens it
  CHECK(D1 > 0);
}
