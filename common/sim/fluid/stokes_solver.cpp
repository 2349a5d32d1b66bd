// Steady Stokes on the periodic grid: 3 forward transforms (out of place, so the force arrays
// survive and only the patch the membrane touched needs clearing next step), the projected
// Green's function per mode, 3 in-place inverse transforms; both sets pruned to the rows the
// membrane touches when that is cheaper (pruned_transforms.hpp). The hot path of a ghost-cell job.
#include "sim/fluid/fft_pair.hpp"
#include "sim/fluid/fftw_buffer.hpp"
#include "sim/fluid/fluid_solver.hpp"
#include "sim/fluid/stokes_solver.hpp"
#include "sim/fluid/pruned_transforms.hpp"
#include "sim/target_clones.hpp"

#include <omp.h>

#include <algorithm>
#include <vector>

namespace ghostflow::sim {
namespace {

class StokesSolver final : public FluidSolver {
 public:
  StokesSolver(const PeriodicGrid& g, const FluidOptions& o)
      : FluidSolver(g),
        frc_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        vel_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        fft_(g, frc_[0].data(), vel_[0].data(), o.planning, o.threads),
        pruned_(g, frc_[0].data(), vel_[0].data(), o.planning, o.threads),
        sx_(axis_symbols(o.symbols, g.n, g.h, g.n)),
        sz_(axis_symbols(o.symbols, g.n, g.h, g.nz_complex)),
        threads_(o.threads),
        row_factors_(std::size_t(std::max(1, o.threads)) * 2 * g.nz_complex) {}

  double* force(int c) override { return frc_[c].data(); }
  const double* velocity(int c) const override { return vel_[c].data(); }
  void clear_forces() override {
    const std::size_t n = frc_[0].size();
    for (auto& b : frc_) {
      double* p = b.data();
#pragma omp parallel for num_threads(threads_) schedule(static)
      for (std::size_t i = 0; i < n; ++i) p[i] = 0.0;
    }
  }
  // The forward transform is out of place: the force arrays still hold what was spread.
  bool forces_survive_solve() const override { return true; }
  long bytes() const override { return fluid_solver_bytes(grid_, false); }

  using FluidSolver::solve;
  void solve(const std::vector<std::uint8_t>* rows) override {
    const bool pruned = rows && pruned_.worth_it(*rows);
    for (int c = 0; c < 3; ++c)
      pruned ? pruned_.forward(frc_[c].data(), vel_[c].data()) : fft_.forward(frc_[c].data(), vel_[c].data());
    apply_green();
    for (auto& b : vel_) pruned ? pruned_.inverse(b.data()) : fft_.inverse(b.data());
  }

 private:
  // u = (f - s (s.f)/|s|^2) / lap per mode, one (x, y) row of modes at a time: first the row's
  // two factors per mode (green = 1/lap; q = 1/(lap |s|^2), or 0 where the discrete gradient s
  // vanishes and pressure cannot act; both 0 for the modes the solver zeroes), then the update
  // of the three components, u = green f - s (s.f) q; both loops are branch-free and vectorise
  // (compiled twice, as the membrane's kernels are: baseline and x86-64-v3).
  void apply_green() {
    const PeriodicGrid& g = grid_;
    const int n = g.n, nzc = g.nz_complex;
    const double norm = 1.0 / (double(n) * n * n);  // FFTW transforms are unnormalised
    double* fx = vel_[0].data();  // complex coefficients as (re, im) pairs
    double* fy = vel_[1].data();
    double* fz = vel_[2].data();
#pragma omp parallel num_threads(threads_)
    {
      double* green = row_factors_.data() + std::size_t(omp_get_thread_num()) * 2 * nzc;
      double* q = green + nzc;
#pragma omp for schedule(static)
      for (int kx = 0; kx < n; ++kx) {
        for (int ky = 0; ky < n; ++ky) {
          const double ax = sx_.d[kx], ay = sx_.d[ky];
          const double lxy = sx_.lap[kx] + sx_.lap[ky];
          const double sxy = ax * ax + ay * ay;
          const double keep_xy = sx_.keep[kx] && sx_.keep[ky] ? 1.0 : 0.0;
          row_factors(nzc, lxy, sxy, keep_xy, norm, green, q);
          const std::size_t row = 2 * g.mode(kx, ky, 0);
          update_row(nzc, ax, ay, sz_.d.data(), green, q, fx + row, fy + row, fz + row);
        }
      }
    }
  }

  // Selects of constants written as arithmetic on 0/1 flags: GCC turns `s2 > 0 ? s2 : 1` into
  // branches around the divisions, which stops the loop from vectorising.
  GHOSTFLOW_TARGET_CLONES void row_factors(int nzc, double lxy, double sxy, double keep_xy, double norm, double* __restrict green,
                   double* __restrict q) const {
    const double *__restrict dz = sz_.d.data(), *__restrict lz = sz_.lap.data();
    const char* __restrict kz = sz_.keep.data();
    for (int k = 0; k < nzc; ++k) {
      const double lap = lxy + lz[k], s2 = sxy + dz[k] * dz[k];
      const double no_lap = double(lap == 0.0), no_s = double(!(s2 > 0.0));  // 1 where it vanishes
      const double keep = keep_xy * double(kz[k] != 0) * (1.0 - no_lap);
      const double inv_lap = norm / (lap + no_lap);
      green[k] = keep * inv_lap;
      q[k] = keep * (1.0 - no_s) * inv_lap / (s2 + no_s);
    }
  }

  GHOSTFLOW_TARGET_CLONES static void update_row(int nzc, double ax, double ay, const double* __restrict dz, const double* __restrict green,
                         const double* __restrict q, double* __restrict fx, double* __restrict fy,
                         double* __restrict fz) {
    for (int k = 0; k < nzc; ++k) {
      const double az = dz[k];
      for (int p = 0; p < 2; ++p) {  // real and imaginary parts
        const double x = fx[2 * k + p], y = fy[2 * k + p], z = fz[2 * k + p];
        const double sq = (ax * x + ay * y + az * z) * q[k];
        fx[2 * k + p] = x * green[k] - ax * sq;
        fy[2 * k + p] = y * green[k] - ay * sq;
        fz[2 * k + p] = z * green[k] - az * sq;
      }
    }
  }

  FftwBuffer frc_[3];  // force densities (spread here; kept through the solve)
  FftwBuffer vel_[3];  // Fourier coefficients, then the velocity after the in-place inverse
  FftPair fft_;
  PrunedTransforms pruned_;
  AxisSymbols sx_;  // x and y share the full-length table
  AxisSymbols sz_;  // half-length r2c axis
  int threads_;
  std::vector<double> row_factors_;  // per thread: one row's green and q (apply_green)
};

}  // namespace

std::unique_ptr<FluidSolver> make_stokes_solver(const PeriodicGrid& g, const FluidOptions& o) {
  return std::make_unique<StokesSolver>(g, o);
}

}  // namespace ghostflow::sim
