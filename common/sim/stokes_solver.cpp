// Steady Stokes on the periodic grid, in place: 3 forward transforms, the projected Green's
// function per mode, 3 inverse transforms. This is the hot path of a ghost-cell job.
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
        buf_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        fft_(g, buf_[0].data(), o.planning, o.threads),
        sx_(axis_symbols(o.symbols, g.n, g.h, g.n)),
        sz_(axis_symbols(o.symbols, g.n, g.h, g.nz_complex)),
        threads_(o.threads) {}

  double* force(int c) override { return buf_[c].data(); }
  const double* velocity(int c) const override { return buf_[c].data(); }
  void clear_forces() override {
    // The arrays hold last step's velocity: zeroing them is a full memory sweep, shared by threads.
    const std::size_t n = buf_[0].size();
    for (auto& b : buf_) {
      double* p = b.data();
#pragma omp parallel for num_threads(threads_) schedule(static)
      for (std::size_t i = 0; i < n; ++i) p[i] = 0.0;
    }
  }
  long bytes() const override { return long(3 * buf_[0].size() * sizeof(double)); }

  void solve() override {
    for (auto& b : buf_) fft_.forward(b.data());
    apply_green();
    for (auto& b : buf_) fft_.inverse(b.data());
  }

 private:
  void apply_green() {
    const PeriodicGrid& g = grid_;
    const int n = g.n, nzc = g.nz_complex;
    const double norm = 1.0 / (double(n) * n * n);  // FFTW transforms are unnormalised
    cplx* fx = reinterpret_cast<cplx*>(buf_[0].data());
    cplx* fy = reinterpret_cast<cplx*>(buf_[1].data());
    cplx* fz = reinterpret_cast<cplx*>(buf_[2].data());
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int kx = 0; kx < n; ++kx) {
      for (int ky = 0; ky < n; ++ky) {
        const double ax = sx_.d[kx], ay = sx_.d[ky];
        const double lxy = sx_.lap[kx] + sx_.lap[ky];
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
          const double s2 = ax * ax + ay * ay + az * az;
          const cplx sdotf = ax * fx[m] + ay * fy[m] + az * fz[m];
          // Where the discrete gradient vanishes (FD Nyquist combinations) pressure cannot act.
          const cplx q = s2 > 0.0 ? sdotf / s2 : cplx(0.0);
          const double green = norm / lap;
          fx[m] = (fx[m] - ax * q) * green;
          fy[m] = (fy[m] - ay * q) * green;
          fz[m] = (fz[m] - az * q) * green;
        }
      }
    }
  }

  FftwBuffer buf_[3];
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
