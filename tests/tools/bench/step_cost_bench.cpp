// Step-cost benchmark: time per step of a Stokes capsule job split into its phases, next to the
// bare FFTW floor measured in the same run (the transforms one Stokes step needs: 3 forward and
// 3 inverse real 3D transforms of N^3, same threads, same plan flags), and the peak memory of
// whole jobs. Ratios, not absolute times, are what compare across noisy machines; every figure
// is a median over steps or repetitions, which a preempted step does not move.
//
//   ghostflow_bench [--threads 2] [--grids 32,64,128] [--n 36] [--steps 40] [--bending KB]
//
// --bending KB adds Helfrich bending of modulus kb = KB (c0 = 0) to the membrane: the forces
// column then holds the elastic and the bending term.
#include "sim/coupling/coupled_system.hpp"
#include "sim/diagnostics/cross_section.hpp"
#include "sim/fluid/fft_pair.hpp"
#include "sim/fluid/fftw_buffer.hpp"
#include "sim/membrane/geometry.hpp"
#include "sim/membrane/initial_mesh.hpp"
#include "sim/run/simulation.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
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

// `bending_kb`: Helfrich bending modulus kb of the membrane (0: none).
Scene bench_scene(int grid, int n, int threads, int steps, double bending_kb = 0) {
  Scene sc;
  sc.name = "bench";
  sc.capsule().membrane.law = LawType::neo_hookean;
  sc.capsule().membrane.G = 0.0125;
  sc.capsule().mesh.n = n;
  sc.capsule().membrane.bending.modulus = bending_kb;
  sc.domain.grid = grid;
  sc.time.dt = 0.001;
  sc.time.end = steps * sc.time.dt;
  sc.numerics.threads = threads;
  sc.numerics.planning = FftPlanning::measure;
  sc.outputs.every = 0.01;
  sc.outputs.series = {Observable::taylor, Observable::area, Observable::volume};
  return sc;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The bare FFTW floor of one Stokes step: 3 forward and 3 inverse real transforms of the grid,
// the same threads and FFTW_MEASURE flags, planned once.
class FftwFloor {
 public:
  FftwFloor(int grid, int threads)
      : g_(grid, 4.0), a_(g_.real_size()), b_(g_.real_size()), c_(g_.real_size()),
        fft_(g_, a_.data(), FftPlanning::measure, threads) {}
  double once_ms() {
    const auto t0 = Clock::now();
    for (auto* p : {&a_, &b_, &c_}) fft_.forward(p->data());
    for (auto* p : {&a_, &b_, &c_}) fft_.inverse(p->data());
    return ms_since(t0);
  }

 private:
  PeriodicGrid g_;
  FftwBuffer a_, b_, c_;
  FftPair fft_;
};

struct Phases {
  PhaseTimes coupled;  // forces, spread, fluid, interpolate (the engine's own timers)
  double move = 0, diag = 0;
  double floor = 0;  // median of the floor's repetitions, one right after each step
  double ratio = 0;  // median over the steps of step / the floor measured right after it (diag amortised)
  double total() const {
    return coupled.forces + coupled.spread + coupled.fluid + coupled.interpolate + move + diag;
  }
};

// Times the engine's own step (CoupledSystem::velocity + the Euler update + the diagnostics of a
// taylor/area/volume job sampled every 10th step) over `steps` after two warm-up steps: each
// phase's median over the steps (the diagnostics' over the sampled steps, divided by 10), so that
// a step preempted by a neighbour on a shared machine does not move the figures. The FFTW floor
// is timed once right after each step, so that step and floor see the same machine: on this
// shared VM the floor alone moved by 25 % between runs minutes apart, which a floor measured
// after all the steps turned into the ratio's noise.
Phases step_phases_ms(int grid, int n, int threads, int steps, double bending_kb) {
  const Scene sc = bench_scene(grid, n, threads, steps, bending_kb);
  const auto meshes = build_capsule_meshes(sc);
  const TriMesh mesh = concatenate(meshes);
  WorkCounters work;
  CoupledSystem sys(sc, meshes, work);
  Positions x = mesh.nodes;
  std::vector<Vec3> u, u_mem;
  std::vector<double> forces, spread, fluid, interp, move, diag, floors, ratios;
  FftwFloor floor(grid, threads);
  const int stride = 10;  // outputs.every / dt
  for (int s = -2; s < steps; ++s) {
    PhaseTimes t{};
    sys.velocity(x, u, u_mem, &t);
    auto t0 = Clock::now();
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += sc.time.dt * u[i];
    const double moved = ms_since(t0);
    double sampled = -1;
    if (s % stride == 0) {
      t0 = Clock::now();
      const double zc = volume_centroid(x, mesh.tris).z();
      volatile double d = section_shape(cut_section(x, mesh.tris, zc)).taylor_D;
      volatile double a = surface_area(x, mesh.tris);
      volatile double v = enclosed_volume(x, mesh.tris);
      (void)d, (void)a, (void)v;
      sampled = ms_since(t0);
    }
    const double floor_ms = floor.once_ms();
    if (s < 0) continue;
    floors.push_back(floor_ms);
    ratios.push_back((t.forces + t.spread + t.fluid + t.interpolate + moved) / floor_ms);
    forces.push_back(t.forces), spread.push_back(t.spread), fluid.push_back(t.fluid);
    interp.push_back(t.interpolate), move.push_back(moved);
    if (sampled >= 0) diag.push_back(sampled);
  }
  Phases p;
  p.coupled.forces = median(forces), p.coupled.spread = median(spread), p.coupled.fluid = median(fluid);
  p.coupled.interpolate = median(interp), p.move = median(move), p.diag = median(diag) / stride;
  p.floor = median(floors), p.ratio = median(ratios) + p.diag / p.floor;  // diag: amortised
  return p;
}

// Peak resident memory (MiB) of a whole job, measured in a fresh process (this binary re-run with
// --peak-child): fork() alone would inherit OpenMP's thread pool, which does not survive a fork.
double job_peak_mib(int grid, int n, int threads) {
  const std::string cmd = "/proc/" + std::to_string(getpid()) + "/exe --peak-child " +
                          std::to_string(grid) + " --n " + std::to_string(n) + " --threads " +
                          std::to_string(threads);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  double mib = -1;
  if (std::fscanf(p, "%lf", &mib) != 1) mib = -1;
  pclose(p);
  return mib;
}

int peak_child(int grid, int n, int threads) {
  MemorySink sink;
  run_simulation(bench_scene(grid, n, threads, 3), sink);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%.1f\n", ru.ru_maxrss / 1024.0);
  return 0;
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
  int threads = 2, n = 36, steps = 40, child_grid = 0;
  double bending_kb = 0;
  std::vector<int> grids{32, 64, 128};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--grids")) grids = parse_list(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--n")) n = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--peak-child")) child_grid = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--bending")) bending_kb = std::atof(argv[i + 1]);
  }
  if (child_grid > 0) return peak_child(child_grid, n, threads);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("ghostflow step cost: cubed sphere n=%d (%d nodes), %d threads, FFTW_MEASURE, "
              "%d steps%s\n", n, 6 * n * n + 2, threads, steps, bending_kb > 0 ? ", with bending" : "");
  std::printf("%6s %9s %9s %9s %9s %9s %9s %9s %9s %7s\n", "grid", "forces", "spread", "fluid",
              "interp", "diag", "move", "step", "floor", "ratio");
  for (int grid : grids) {
    const Phases p = step_phases_ms(grid, n, threads, steps, bending_kb);
    std::printf("%4d^3 %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %7.2f\n", grid,
                p.coupled.forces, p.coupled.spread, p.coupled.fluid, p.coupled.interpolate, p.diag,
                p.move, p.total(), p.floor, p.ratio);
  }
  std::printf("(ms per step, medians over the steps; diag amortised over an output every 10 steps; "
              "step = sum of the phases; floor timed right after each step; ratio = the median of "
              "step/floor over the steps)\n");
  for (int grid : grids)
    if (grid >= 64)
      std::printf("peak memory of a %d^3 job: %.1f MiB\n", grid, job_peak_mib(grid, n, threads));
  return 0;
}
