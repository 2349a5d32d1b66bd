// Stiff-membrane benchmark: the cost of reaching gamma_dot t = 1 with the explicit step at 0.8 of
// its stable limit against the linearly implicit steps (semi_implicit, ros2) at the dt they are
// run with, for the 2:1 oblate Evans-Skalak ghost at G = 0.03 on 32^3 at a moderate (beta 100) and
// the red-cell (beta 8.3e4) area modulus. Each integrator runs a few steps in this process, one
// after the other; the time to gd t = 1 is its measured time per step times the steps it needs.
// Ratios measured in one run are what compare across noisy machines. Each beta also runs the
// semi-implicit step with the area term on node patches.
//
//   ghostflow_stiff_bench [--threads 2] [--n 24] [--steps 6]
#include "sim/run/simulation.hpp"
#include "sim/time/stable_dt_estimate.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <tuple>

using namespace ghostflow::sim;

namespace {

Scene oblate(double beta, int n, int threads) {
  Scene sc;
  sc.name = "stiff-bench";
  auto& c = sc.capsule();
  c.shape.type = ShapeType::spheroid;
  c.shape.aspect = 0.5;
  c.shape.tilt_deg = 45;
  c.shape.reference_radius = ReferenceRadius::equal_area;
  c.mesh.n = n;
  c.membrane.law = LawType::evans_skalak;
  c.membrane.G = 0.03;
  c.membrane.beta = beta;
  sc.domain.grid = 32;
  sc.numerics.threads = threads;
  sc.numerics.planning = FftPlanning::measure;
  sc.outputs.series = {Observable::taylor};
  return sc;
}

struct Cost {
  double step_ms = 0, iterations = 0;
  bool ok = false;
};

Cost run(Scene sc, Integrator integrator, double dt, int steps) {
  sc.numerics.integrator = integrator;
  sc.time.dt = dt;
  sc.time.end = steps * dt;
  sc.outputs.every = sc.time.end;
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  Cost c;
  c.ok = r.status == RunSummary::Status::succeeded;
  c.step_ms = r.step_ms;
  if (r.implicit && r.steps > 0) c.iterations = double(r.implicit->iterations) / double(r.steps);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, n = 24, steps = 6;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--n")) n = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
  }
  std::printf("stiff step cost: 2:1 oblate Evans-Skalak ghost, G 0.03, 32^3, cubed sphere n=%d, %d threads, "
              "%d steps each\n",
              n, threads, steps);
  std::printf("%8s %14s %10s %10s %12s %14s %12s\n", "beta", "integrator", "dt", "ms/step", "GMRES/step",
              "s to gd t = 1", "vs explicit");
  struct Case {
    double beta, dt_semi, dt_ros2;
  };
  // The implicit steps' dt: what the table of docs/results.md#stiff-membranes-semi_implicit-and-ros2 found accurate (ros2 within 0.03 % of rk2 at
  // beta 100; both agreeing to 1e-5 at beta 8.3e4).
  for (const Case& k : {Case{100, 0.02, 0.04}, Case{8.3e4, 1e-3, 2e-3}}) {
    const Scene sc = oblate(k.beta, n, threads);
    const double dt_explicit = 0.8 * estimate_stable_dt(sc).dt_max;
    const Cost e = run(sc, Integrator::euler, dt_explicit, steps);
    const double explicit_s = e.step_ms * 1e-3 / dt_explicit;
    std::printf("%8.3g %14s %10.3g %10.2f %12s %14.1f %12s\n", k.beta, "euler (0.8 lim)", dt_explicit, e.step_ms, "-",
                explicit_s, "1");
    // The semi-implicit step also with the area term on node patches (nodal_area.hpp), which
    // does not lock the stiff membrane: its cost against the per-element term's.
    Scene node_patches = sc;
    node_patches.capsule().membrane.area_discretisation = AreaDiscretisation::node;
    const Scene& nodal = node_patches;
    for (const auto& [scene, integrator, name, dt] :
         {std::tuple{&sc, Integrator::semi_implicit, "semi_implicit", k.dt_semi},
          std::tuple{&sc, Integrator::ros2, "ros2", k.dt_ros2},
          std::tuple{&nodal, Integrator::semi_implicit, "semi (nodes)", k.dt_semi}}) {
      const Cost c = run(*scene, integrator, dt, steps);
      const double s = c.step_ms * 1e-3 / dt;
      std::printf("%8.3g %14s %10.3g %10.2f %12.1f %14.1f %11.2fx%s\n", k.beta, name, dt, c.step_ms, c.iterations, s,
                  explicit_s / s, c.ok ? "" : " (failed)");
    }
  }
  std::printf("(vs explicit: how many times faster than explicit Euler at 0.8 of its limit)\n");
}
