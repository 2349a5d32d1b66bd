#include "sim/fluid/shear_driver.hpp"

#include "sim/fluid/fourier_symbols.hpp"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <stdexcept>

#include "sim/fluid/fft_plans.hpp"

namespace ghostflow::sim {
namespace {

// u(j) solving  L u = f  on the periodic line with the fluid's own Laplacian symbol,
// for f = +1 at j = 0 and -1 at j = 1 (a force dipole), zero mean.
std::vector<double> unit_dipole_response(const PeriodicGrid& g, Symbols symbols) {
  const int n = g.n;
  const AxisSymbols s = axis_symbols(symbols, n, g.h, n / 2 + 1);
  std::vector<double> f(n, 0.0), u(n, 0.0);
  std::vector<std::complex<double>> fh(n / 2 + 1);
  f[0] = 1.0;
  f[1] = -1.0;
  {
    std::lock_guard lock(fftw_planner_mutex());
    fftw_plan_with_nthreads(1);
    fftw_plan p = fftw_plan_dft_r2c_1d(n, f.data(), reinterpret_cast<fftw_complex*>(fh.data()),
                                       FFTW_ESTIMATE);
    fftw_execute(p);
    fftw_destroy_plan(p);
  }
  for (int m = 0; m <= n / 2; ++m)
    fh[m] = (s.lap[m] > 0 && s.keep[m]) ? fh[m] / (s.lap[m] * n) : 0.0;
  {
    std::lock_guard lock(fftw_planner_mutex());
    fftw_plan_with_nthreads(1);
    fftw_plan p = fftw_plan_dft_c2r_1d(n, reinterpret_cast<fftw_complex*>(fh.data()), u.data(),
                                       FFTW_ESTIMATE);
    fftw_execute(p);
    fftw_destroy_plan(p);
  }
  return u;
}

}  // namespace

ShearDriver::ShearDriver(Driver driver, const PeriodicGrid& g, Symbols symbols, KernelType kernel,
                         double rate)
    : driver_(driver), grid_(g), kernel_(kernel), rate_(rate) {
  if (driver == Driver::imposed) {
    y0_ = 0.5 * g.box;
    return;
  }
  fftw_init_threads_once();
  const std::vector<double> unit = unit_dipole_response(g, symbols);
  // The capsule feels the grid velocity through the kernel, so the rate is measured the same way:
  // the mean slope of the interpolated velocity across a whole number of cells (which cancels the
  // kernel's cell-periodic ripple exactly) over the half of the box centred between the planes'
  // periodic images, y = L/2 + h/2, where the capsule sits. Spectral symbols leave a Gibbs ripple
  // near the planes that this window keeps out. With FD symbols this reproduces gamma L/h^2.
  profile_ = unit;
  plane_force_ = 1.0;
  const double centre = 0.5 * (g.box + g.h);
  const double half = g.h * (g.n / 4);
  const double slope =
      (velocity_at(Vec3(0, centre + half, 0)) - velocity_at(Vec3(0, centre - half, 0))) / (2 * half);
  if (!(slope > 0)) throw std::logic_error("force-plane dipole gives a non-positive shear rate");
  plane_force_ = rate / slope;
  for (double& u : profile_) u *= plane_force_;
  y0_ = centre - velocity_at(Vec3(0, centre, 0)) / rate;
}

double ShearDriver::velocity_at(const Vec3& x) const {
  if (driver_ == Driver::imposed) return rate_ * (x.y() - y0_);
  const Weights1D w = kernel_weights(kernel_, x.y() / grid_.h);
  double u = 0;
  for (int m = 0; m < 4; ++m) u += w.w[m] * profile_[grid_.wrap(w.i0 + m)];
  return u;
}

void ShearDriver::add_plane_forces(double* fx) const {
  if (driver_ != Driver::force_planes) return;
  for (int ix = 0; ix < grid_.n; ++ix)
    for (int iz = 0; iz < grid_.n; ++iz) {
      fx[grid_.at(ix, 0, iz)] += plane_force_;
      fx[grid_.at(ix, 1, iz)] -= plane_force_;
    }
}

}  // namespace ghostflow::sim
