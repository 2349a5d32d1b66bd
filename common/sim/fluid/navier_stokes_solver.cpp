// Unsteady Navier-Stokes, Re (du/dt + div(u u)) = -grad p + lap u + f, div u = 0:
//   (Re/dt + L/2) u^{n+1} = P[(Re/dt - L/2) u^n - Re N(u^n) + f^n],   L = -lap symbol >= 0,
// Crank-Nicolson for the viscous term (implicit, in Fourier space), explicit Euler for the
// advection N = div(u u) computed pseudo-spectrally with the same derivative symbol, and the
// projection P onto divergence-free fields. The state u^n is kept both in Fourier space and in
// physical space; solve() writes u^{n+1} to separate arrays (the advection term's, then out_),
// which advance() swaps in, so that solving twice within a step gives the same answer.
#include "sim/fluid/fft_pair.hpp"
#include "sim/fluid/fftw_buffer.hpp"
#include "sim/fluid/navier_stokes_solver.hpp"

#include <algorithm>
#include <complex>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace ghostflow::sim {
namespace {

using cplx = std::complex<double>;

class NavierStokesSolver final : public FluidSolver {
 public:
  NavierStokesSolver(const PeriodicGrid& g, const FluidOptions& o)
      : FluidSolver(g),
        vel_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        frc_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        uhat_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        nhat_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        out_{FftwBuffer(g.real_size()), FftwBuffer(g.real_size()), FftwBuffer(g.real_size())},
        prod_(g.real_size()),
        fft_(g, prod_.data(), o.planning, o.threads),
        sx_(axis_symbols(o.symbols, g.n, g.h, g.n)),
        sz_(axis_symbols(o.symbols, g.n, g.h, g.nz_complex)),
        re_(o.reynolds),
        dt_(o.dt),
        threads_(o.threads) {
    if (!(o.dt > 0)) throw std::invalid_argument("Navier-Stokes solver needs dt > 0");
  }

  double* force(int c) override { return frc_[c].data(); }
  const double* velocity(int c) const override { return solved_ ? out_[c].data() : vel_[c].data(); }
  void clear_forces() override {
    for (auto& b : frc_) std::fill(b.data(), b.data() + b.size(), 0.0);
  }
  long bytes() const override { return fluid_solver_bytes(grid_, true); }

  void set_initial_velocity(
      const std::function<double(int, int, int, int)>& u0) override {
    const PeriodicGrid& g = grid_;
    for (int c = 0; c < 3; ++c) {
      for (int ix = 0; ix < g.n; ++ix)
        for (int iy = 0; iy < g.n; ++iy)
          for (int iz = 0; iz < g.n; ++iz) vel_[c].data()[g.at(ix, iy, iz)] = u0(c, ix, iy, iz);
      std::memcpy(uhat_[c].data(), vel_[c].data(), prod_.size() * sizeof(double));
      fft_.forward(uhat_[c].data());
    }
  }

  // The state is u^n in both spaces; both are saved bit for bit, so that a resumed run does not
  // pick up the round-off of a fresh transform.
  void save_state(StateWriter& w) const override {
    for (int c = 0; c < 3; ++c) {
      w.reals(std::vector<double>(vel_[c].data(), vel_[c].data() + vel_[c].size()));
      w.reals(std::vector<double>(uhat_[c].data(), uhat_[c].data() + uhat_[c].size()));
    }
  }

  void load_state(StateReader& r) override {
    for (int c = 0; c < 3; ++c)
      for (FftwBuffer* b : {&vel_[c], &uhat_[c]}) {
        const std::vector<double> v = r.reals();
        if (v.size() != b->size()) throw std::runtime_error("checkpoint state: the fluid grid differs");
        std::copy(v.begin(), v.end(), b->data());
      }
    solved_ = false;
  }

  using FluidSolver::solve;
  void solve(const std::vector<std::uint8_t>*) override {  // the velocity is the state: all of it
    advection();
    for (auto& b : frc_) fft_.forward(b.data());
    end_of_step_modes();
    for (int c = 0; c < 3; ++c) {
      std::memcpy(out_[c].data(), nhat_[c].data(), prod_.size() * sizeof(double));
      fft_.inverse(out_[c].data());
      const double norm = 1.0 / (double(grid_.n) * grid_.n * grid_.n);
      double* v = out_[c].data();
      const std::size_t sz = prod_.size();
#pragma omp parallel for num_threads(threads_) schedule(static)
      for (std::size_t i = 0; i < sz; ++i) v[i] *= norm;
    }
    solved_ = true;
  }

  void advance() override {
    if (!solved_) return;
    for (int c = 0; c < 3; ++c) {
      swap(uhat_[c], nhat_[c]);
      swap(vel_[c], out_[c]);
    }
    solved_ = false;
  }

 private:
  // nhat_a = sum_b i d_b FFT(u_a u_b), one product field at a time to bound memory.
  void advection() {
    const PeriodicGrid& g = grid_;
    for (auto& b : nhat_) std::fill(b.data(), b.data() + b.size(), 0.0);
    for (int a = 0; a < 3; ++a) {
      for (int b = a; b < 3; ++b) {
        const double* ua = vel_[a].data();
        const double* ub = vel_[b].data();
        double* p = prod_.data();
        const std::size_t sz = prod_.size();
        for (std::size_t i = 0; i < sz; ++i) p[i] = ua[i] * ub[i];
        fft_.forward(p);
        const cplx* ph = reinterpret_cast<const cplx*>(p);
        cplx* na = reinterpret_cast<cplx*>(nhat_[a].data());
        cplx* nb = reinterpret_cast<cplx*>(nhat_[b].data());
        const cplx I(0.0, 1.0);
        for (int kx = 0; kx < g.n; ++kx)
          for (int ky = 0; ky < g.n; ++ky)
            for (int kz = 0; kz < g.nz_complex; ++kz) {
              const std::size_t m = g.mode(kx, ky, kz);
              const double d[3] = {sx_.d[kx], sx_.d[ky], sz_.d[kz]};
              na[m] += I * d[b] * ph[m];
              if (a != b) nb[m] += I * d[a] * ph[m];
            }
      }
    }
  }

  // u^{n+1} per mode, written over the advection term of the same mode (read first).
  void end_of_step_modes() {
    const PeriodicGrid& g = grid_;
    const cplx* u[3];
    cplx* nl[3];
    const cplx* f[3];
    for (int c = 0; c < 3; ++c) {
      u[c] = reinterpret_cast<const cplx*>(uhat_[c].data());
      nl[c] = reinterpret_cast<cplx*>(nhat_[c].data());
      f[c] = reinterpret_cast<const cplx*>(frc_[c].data());
    }
    const double a = re_ / dt_;
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int kx = 0; kx < g.n; ++kx)
      for (int ky = 0; ky < g.n; ++ky)
        for (int kz = 0; kz < g.nz_complex; ++kz) {
          const std::size_t m = g.mode(kx, ky, kz);
          const double s[3] = {sx_.d[kx], sx_.d[ky], sz_.d[kz]};
          const double lap = sx_.lap[kx] + sx_.lap[ky] + sz_.lap[kz];
          if (!(sx_.keep[kx] && sx_.keep[ky] && sz_.keep[kz]) || lap == 0.0) {
            for (int c = 0; c < 3; ++c) nl[c][m] = 0.0;
            continue;
          }
          cplx r[3];
          for (int c = 0; c < 3; ++c) r[c] = (a - 0.5 * lap) * u[c][m] - re_ * nl[c][m] + f[c][m];
          const double s2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
          const cplx q = s2 > 0 ? (s[0] * r[0] + s[1] * r[1] + s[2] * r[2]) / s2 : cplx(0.0);
          const double inv = 1.0 / (a + 0.5 * lap);
          for (int c = 0; c < 3; ++c) nl[c][m] = (r[c] - s[c] * q) * inv;
        }
  }

  FftwBuffer vel_[3], frc_[3], uhat_[3], nhat_[3], out_[3];
  FftwBuffer prod_;
  FftPair fft_;
  AxisSymbols sx_, sz_;
  double re_, dt_;
  int threads_;
  bool solved_ = false;  // out_ and nhat_ hold a solve() not yet advanced to
};

}  // namespace

std::unique_ptr<FluidSolver> make_navier_stokes_solver(const PeriodicGrid& g, const FluidOptions& o) {
  return std::make_unique<NavierStokesSolver>(g, o);
}

}  // namespace ghostflow::sim
