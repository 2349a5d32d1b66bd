// Step-cost benchmark: time per step of a Stokes capsule job split into its phases, next to the
// bare FFTW floor measured in the same run (the transforms one Stokes step needs: 3 forward and
// 3 inverse real 3D transforms of N^3, same threads, same plan flags), and the peak memory of
// whole jobs. Ratios, not absolute times, are what compare across noisy machines.
//
//   ghostflow_bench [--threads 2] [--grids 32,64,128] [--n 36] [--steps 40]
#include "sim/cross_section.hpp"
#include "sim/fft_pair.hpp"
#include "sim/fluid_solver.hpp"
#include "sim/geometry.hpp"
#include "sim/ib_coupling.hpp"
#include "sim/membrane_model.hpp"
#include "sim/shear_driver.hpp"
#include "sim/simulation.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace ghostflow::sim;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Scene bench_scene(int grid, int n, int threads, int steps) {
  Scene sc;
  sc.name = "bench";
  sc.membrane.law = LawType::neo_hookean;
  sc.membrane.G = 0.0125;
  sc.mesh.n = n;
  sc.domain.grid = grid;
  sc.time.dt = 0.001;
  sc.time.end = steps * sc.time.dt;
  sc.numerics.threads = threads;
  sc.numerics.planning = FftPlanning::measure;
  sc.outputs.every = 0.01;
  sc.outputs.taylor = sc.outputs.area = sc.outputs.volume = true;
  return sc;
}

// Median-free but warm: one untimed repetition, then the mean of `reps`.
double fftw_floor_ms(int grid, int threads, int reps) {
  const PeriodicGrid g(grid, 4.0);
  FftwBuffer a(g.real_size()), b(g.real_size()), c(g.real_size());
  FftPair fft(g, a.data(), FftPlanning::measure, threads);
  auto once = [&] {
    for (auto* p : {&a, &b, &c}) fft.forward(p->data());
    for (auto* p : {&a, &b, &c}) fft.inverse(p->data());
  };
  once();
  const auto t0 = Clock::now();
  for (int r = 0; r < reps; ++r) once();
  return ms_since(t0) / reps;
}

struct Phases {
  double forces = 0, spread = 0, fluid = 0, interp = 0, diag = 0, move = 0;
  double total() const { return forces + spread + fluid + interp + diag + move; }
};

Phases step_phases_ms(int grid, int n, int threads, int steps) {
  const Scene sc = bench_scene(grid, n, threads, steps);
  const TriMesh mesh = build_initial_mesh(sc);
  const PeriodicGrid g(grid, sc.domain.box);
  MembraneModel membrane(mesh, StrainEnergy::from_spec(sc.membrane), threads);
  IbCoupling ib(g, sc.numerics.kernel, threads);
  FluidOptions fo;
  fo.planning = FftPlanning::measure;
  fo.threads = threads;
  auto fluid = make_fluid_solver(g, fo);
  const ShearDriver driver(Driver::force_planes, g, fo.symbols, sc.numerics.kernel, 1.0);
  Positions x = mesh.nodes;
  std::vector<Vec3> f, u;
  Phases p;
  const int stride = 10;  // outputs.every / dt: diagnostics run on every 10th step
  for (int s = -2; s < steps; ++s) {  // two warm-up steps
    Phases q;
    auto t = Clock::now();
    membrane.forces(x, f);
    q.forces = ms_since(t);
    t = Clock::now();
    fluid->clear_forces();
    ib.locate(x);
    ib.spread(f, *fluid);
    q.spread = ms_since(t);
    t = Clock::now();
    fluid->solve();
    q.fluid = ms_since(t);
    t = Clock::now();
    ib.interpolate(*fluid, u);
    q.interp = ms_since(t);
    t = Clock::now();
    for (std::size_t i = 0; i < x.size(); ++i) {
      u[i].x() += driver.velocity_at(x[i]);
      x[i] += sc.time.dt * u[i];
    }
    q.move = ms_since(t);
    t = Clock::now();
    if (s % stride == 0) {
      const double zc = volume_centroid(x, mesh.tris).z();
      volatile double d = section_shape(cut_section(x, mesh.tris, zc)).taylor_D;
      volatile double a = surface_area(x, mesh.tris);
      volatile double v = enclosed_volume(x, mesh.tris);
      (void)d, (void)a, (void)v;
    }
    q.diag = ms_since(t);
    if (s >= 0) {
      p.forces += q.forces / steps, p.spread += q.spread / steps, p.fluid += q.fluid / steps;
      p.interp += q.interp / steps, p.diag += q.diag / steps, p.move += q.move / steps;
    }
  }
  return p;
}

// Peak resident memory (MiB) of a whole job run in a child process.
double job_peak_mib(int grid, int n, int threads) {
  const pid_t pid = fork();
  if (pid == 0) {
    MemorySink sink;
    run_simulation(bench_scene(grid, n, threads, 3), sink);
    std::_Exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  return ru.ru_maxrss / 1024.0;
}

std::vector<int> parse_list(const char* s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::atoi(item.c_str()));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, n = 36, steps = 40;
  std::vector<int> grids{32, 64, 128};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--grids")) grids = parse_list(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--n")) n = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
  }
  std::printf("ghostflow step cost: cubed sphere n=%d (%d nodes), %d threads, FFTW_MEASURE, "
              "%d steps\n", n, 6 * n * n + 2, threads, steps);
  std::printf("%6s %9s %9s %9s %9s %9s %9s %9s %9s %7s\n", "grid", "forces", "spread", "fluid",
              "interp", "diag", "move", "step", "floor", "ratio");
  for (int grid : grids) {
    const Phases p = step_phases_ms(grid, n, threads, steps);
    const double floor = fftw_floor_ms(grid, threads, std::max(5, steps / 2));
    std::printf("%4d^3 %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %7.2f\n", grid, p.forces,
                p.spread, p.fluid, p.interp, p.diag, p.move, p.total(), floor, p.total() / floor);
  }
  std::printf("(ms per step; diag amortised over an output every 10 steps; ratio = step/floor)\n");
  for (int grid : grids)
    if (grid >= 64)
      std::printf("peak memory of a %d^3 job: %.1f MiB\n", grid, job_peak_mib(grid, n, threads));
  return 0;
}
