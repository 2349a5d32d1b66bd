#include "fft_pair.hpp"

#include "fft_plans.hpp"

#include <cstring>
#include <stdexcept>
#include <vector>

namespace ghostflow::sim {

FftPair::FftPair(const PeriodicGrid& g, double* sample, FftPlanning planning, int threads) {
  fftw_init_threads_once();
  std::lock_guard lock(fftw_planner_mutex());
  // MEASURE/PATIENT planning overwrites the array: keep its contents.
  std::vector<double> keep(sample, sample + g.real_size());
  fftw_plan_with_nthreads(threads);
  const unsigned flags = fftw_flags(planning);
  auto* c = reinterpret_cast<fftw_complex*>(sample);
  fwd_ = fftw_plan_dft_r2c_3d(g.n, g.n, g.n, sample, c, flags);
  inv_ = fftw_plan_dft_c2r_3d(g.n, g.n, g.n, c, sample, flags);
  std::memcpy(sample, keep.data(), keep.size() * sizeof(double));
  if (!fwd_ || !inv_) throw std::runtime_error("FFTW could not create a plan for the fluid grid");
}

FftPair::~FftPair() {
  std::lock_guard lock(fftw_planner_mutex());
  if (fwd_) fftw_destroy_plan(fwd_);
  if (inv_) fftw_destroy_plan(inv_);
}

}  // namespace ghostflow::sim
