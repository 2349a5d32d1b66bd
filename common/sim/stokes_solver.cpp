// Steady Stokes on the periodic grid: 3 forward transforms (out of place, so the force arrays
// survive and only the patch the membrane touched needs clearing next step), the projected
// Green's function per mode, 3 in-place inverse transforms. The hot path of a ghost-cell job.
#include "fft_pair.hpp"
#include "fluid_solver.hpp"
#include "navier_stokes_solver.hpp"

#include <complex>

namespace ghostflow::sim {
namespace {

using cplx = std::complex<double>;

class StokesSolver final : public FluidSolver {
 public:
  StokesSolver(const PeriodicGrid& g, const FluidOptions& o)
      : FluidSolver(g),
        frc_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        vel_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        fft_(g, frc_[0].data(), vel_[0].data(), o.planning, o.threads),
        sx_(axis_symbols(o.symbols, g.n, g.h, g.n)),
        sz_(axis_symbols(o.symbols, g.n, g.h, g.nz_complex)),
        threads_(o.threads) {}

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

  void solve() override {
    for (int c = 0; c < 3; ++c) fft_.forward(frc_[c].data(), vel_[c].data());
    apply_green();
    for (auto& b : vel_) fft_.inverse(b.data());
  }

 private:
  void apply_green() {
    const PeriodicGrid& g = grid_;
    const int n = g.n, nzc = g.nz_complex;
    const double norm = 1.0 / (double(n) * n * n);  // FFTW transforms are unnormalised
    cplx* fx = reinterpret_cast<cplx*>(vel_[0].data());
    cplx* fy = reinterpret_cast<cplx*>(vel_[1].data());
    cplx* fz = reinterpret_cast<cplx*>(vel_[2].data());
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int kx = 0; kx < n; ++kx) {
      for (int ky = 0; ky < n; ++ky) {
        const double ax = sx_.d[kx], ay = sx_.d[ky];
        const double lxy = sx_.lap[kx] + sx_.lap[ky];
        const double sxy = ax * ax + ay * ay;
        const bool keep_xy = sx_.keep[kx] && sx_.keep[ky];
        const std::size_t row = g.mode(kx, ky, 0);
        for (int kz = 0; kz < nzc; ++kz) {
          const std::size_t m = row + kz;
          const double az = sz_.d[kz];
          const double lap = lxy + sz_.lap[kz];
          if (!(keep_xy && sz_.keep[kz]) || lap == 0.0) {
            fx[m] = fy[m] = fz[m] = 0.0;
            continue;
          }
          const double s2 = sxy + az * az;
          const cplx sdotf = ax * fx[m] + ay * fy[m] + az * fz[m];
          // u = (f - s (s.f)/|s|^2) / lap, with one division per mode. Where the discrete
          // gradient vanishes (FD Nyquist combinations) pressure cannot act.
          const double inv = norm / (lap * (s2 > 0.0 ? s2 : 1.0));
          const double green = s2 > 0.0 ? s2 * inv : inv;
          const cplx q = s2 > 0.0 ? sdotf * inv : cplx(0.0);
          fx[m] = fx[m] * green - ax * q;
          fy[m] = fy[m] * green - ay * q;
          fz[m] = fz[m] * green - az * q;
        }
      }
    }
  }

  FftwBuffer frc_[3];  // force densities (spread here; kept through the solve)
  FftwBuffer vel_[3];  // Fourier coefficients, then the velocity after the in-place inverse
  FftPair fft_;
  AxisSymbols sx_;  // x and y share the full-length table
  AxisSymbols sz_;  // half-length r2c axis
  int threads_;
};

}  // namespace

std::unique_ptr<FluidSolver> make_fluid_solver(const PeriodicGrid& g, const FluidOptions& o) {
  if (o.reynolds > 0.0) return make_navier_stokes_solver(g, o);
  return std::make_unique<StokesSolver>(g, o);
}

}  // namespace ghostflow::sim
