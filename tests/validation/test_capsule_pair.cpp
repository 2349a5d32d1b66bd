// Long validation run (ctest label `long`) of two capsules passing each other in shear
// (docs/jobs.md#several-capsules): the pair of schema/examples/capsule_pair.json in a 16a box, large enough
// that one encounter ends before either capsule meets the other's periodic image. Stokes flow is
// reversible for rigid spheres, which come back to their streamlines; deformable capsules end
// farther apart (Lac, Morel & Barthes-Biesel, J. Fluid Mech. 573, 2007).
#include "sim/run/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>

using namespace ghostflow::sim;

TEST_CASE("two capsules passing each other end with an irreversible cross-stream shift that holds until the next "
          "encounter",
          "[long][capsules]") {
  Scene sc;
  sc.name = "pair";
  sc.capsule().mesh.n = 12;
  sc.capsule().membrane.law = LawType::neo_hookean;
  sc.capsule().membrane.G = 0.05;
  sc.capsules.push_back(sc.capsule());
  sc.capsules[0].center = {-2.0, 0.25, 0};
  sc.capsules[1].center = {2.0, -0.25, 0};
  sc.domain = DomainSpec{16.0, 64};
  sc.time.dt = 0.004;
  sc.time.end = 14.0;
  sc.numerics.threads = 2;
  sc.numerics.planning = FftPlanning::estimate;
  sc.outputs.every = 0.1;
  sc.outputs.series = {Observable::centroid};
  MemorySink sink;
  REQUIRE(run_simulation(sc, sink).status == RunSummary::Status::succeeded);

  double crossed_at = -1, low = 1e9, high = -1e9, mid0 = 0, mid_drift = 0;
  double last_dx = -4.0;
  for (const auto& s : sink.samples) {
    const auto& v = s.values;
    const double dx = v.at("centroid_x") - v.at("centroid_x@1"), dy = v.at("centroid_y") - v.at("centroid_y@1");
    const double mid = 0.5 * (v.at("centroid_y") + v.at("centroid_y@1"));
    if (s.t == 0) mid0 = mid;
    mid_drift = std::max(mid_drift, std::abs(mid - mid0));
    if (crossed_at < 0 && last_dx < 0 && dx >= 0) crossed_at = s.t;
    last_dx = dx;
    if (s.t >= 11.0 - 1e-9) {
      low = std::min(low, dy);
      high = std::max(high, dy);
    }
  }
  std::cout << "capsule pair, 16a box, 64^3: centres pass at gd*t = " << crossed_at << ", cross-stream distance "
            << low << " .. " << high << " a over gd*t 11 .. 14 (0.5 a at the start), mid-plane drift " << mid_drift << "\n";
  CHECK(crossed_at > 4.0);
  CHECK(crossed_at < 9.0);
  // One encounter is over: the separation no longer changes (the next image is ~12 gd*t away).
  CHECK(high - low < 0.05);
  // The shift is irreversible and large: 0.92 a at this resolution, 0.65 a at h = a/8 (docs/results.md).
  CHECK(low - 0.5 > 0.5);
  // The pair is symmetric under a half turn about the vorticity axis through its centre: the
  // midpoint of the two centroids stays on its streamline.
  CHECK(mid_drift < 1e-3);
}
