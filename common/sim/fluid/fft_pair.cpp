#include "sim/fluid/fft_pair.hpp"

#include "sim/fluid/fft_plans.hpp"

#include <cstring>
#include <stdexcept>
#include <vector>

namespace ghostflow::sim {

FftPair::FftPair(const PeriodicGrid& g, double* real_sample, double* complex_sample,
                 FftPlanning planning, int threads) {
  fftw_init_threads_once();
  std::lock_guard lock(fftw_planner_mutex());
  // MEASURE/PATIENT planning overwrites the arrays: keep their contents.
  std::vector<double> keep_r(real_sample, real_sample + g.real_size());
  std::vector<double> keep_c(complex_sample, complex_sample + g.real_size());
  fftw_plan_with_nthreads(threads);
  fftw_bound_planning_time(planning);
  const unsigned flags = fftw_flags(planning);
  auto* c = reinterpret_cast<fftw_complex*>(complex_sample);
  const int n[3] = {g.n, g.n, g.n};
  const int real_embed[3] = {g.n, g.n, g.nz_pad};
  const int complex_embed[3] = {g.n, g.n, g.nz_complex};
  fwd_ = fftw_plan_many_dft_r2c(3, n, 1, real_sample, real_embed, 1, 0, c, complex_embed, 1, 0, flags);
  inv_ = fftw_plan_dft_c2r_3d(g.n, g.n, g.n, c, complex_sample, flags);
  std::memcpy(real_sample, keep_r.data(), keep_r.size() * sizeof(double));
  std::memcpy(complex_sample, keep_c.data(), keep_c.size() * sizeof(double));
  if (!fwd_ || !inv_) {
    if (fwd_) fftw_destroy_plan(fwd_);
    if (inv_) fftw_destroy_plan(inv_);
    throw std::runtime_error("FFTW could not create a plan for the fluid grid");
  }
}

FftPair::~FftPair() {
  std::lock_guard lock(fftw_planner_mutex());
  if (fwd_) fftw_destroy_plan(fwd_);
  if (inv_) fftw_destroy_plan(inv_);
}

}  // namespace ghostflow::sim
