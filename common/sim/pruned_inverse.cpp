#include "pruned_inverse.hpp"

#include "fft_plans.hpp"

#include <cstring>
#include <stdexcept>

namespace ghostflow::sim {

namespace {

// Above this estimated cost, in units of the full 3D plan's, FFTW's own plan is used. The x-pass
// costs about a third of a full transform whatever is needed; the y- and z-passes, done as
// separate plans, measured about 1.3 times what they cost inside FFTW's 3D plan: break-even where
// the needed planes times the mean needed share of their rows' blocks, (planes/N)(1 + rows/N)/2,
// is about 0.75. The bound leaves a margin for the machine's noise.
constexpr double worth_it_below = 0.6;

}  // namespace

PrunedInverse::PrunedInverse(const PeriodicGrid& g, double* sample, FftPlanning planning, int threads)
    : grid_(g), threads_(threads) {
  for (const int b : {8, 4, 2}) {
    if (g.n % b == 0) {
      block_ = b;
      break;
    }
  }
  fftw_init_threads_once();
  std::lock_guard lock(fftw_planner_mutex());
  std::vector<double> keep(sample, sample + g.real_size());  // MEASURE planning overwrites
  fftw_bound_planning_time(planning);
  const unsigned flags = fftw_flags(planning);
  auto* c = reinterpret_cast<fftw_complex*>(sample);
  const int n[1] = {g.n};
  const int column = g.n * g.nz_complex;  // complex values per x-plane: the x-pass's stride
  fftw_plan_with_nthreads(threads);
  x_pass_ = fftw_plan_many_dft(1, n, column, c, nullptr, column, 1, c, nullptr, column, 1, FFTW_BACKWARD, flags);
  // The y- and z-passes run on many planes and blocks at once, one thread each; planes and blocks
  // start at offsets whose alignment may differ from the sample's.
  fftw_plan_with_nthreads(1);
  y_pass_ = fftw_plan_many_dft(1, n, g.nz_complex, c, nullptr, g.nz_complex, 1, c, nullptr, g.nz_complex, 1,
                               FFTW_BACKWARD, flags | FFTW_UNALIGNED);
  z_pass_ = fftw_plan_many_dft_c2r(1, n, block_, c, nullptr, 1, g.nz_complex, sample, nullptr, 1, g.nz_pad,
                                   flags | FFTW_UNALIGNED);
  std::memcpy(sample, keep.data(), keep.size() * sizeof(double));
  if (!x_pass_ || !y_pass_ || !z_pass_) {
    for (fftw_plan p : {x_pass_, y_pass_, z_pass_})
      if (p) fftw_destroy_plan(p);
    throw std::runtime_error("FFTW could not create the plans of the pruned inverse transform");
  }
}

PrunedInverse::~PrunedInverse() {
  std::lock_guard lock(fftw_planner_mutex());
  for (fftw_plan p : {x_pass_, y_pass_, z_pass_})
    if (p) fftw_destroy_plan(p);
}

bool PrunedInverse::worth_it(const std::vector<std::uint8_t>& needed_rows) {
  const int n = grid_.n;
  planes_.clear();
  blocks_.clear();
  for (int ix = 0; ix < n; ++ix) {
    const std::size_t plane_first = std::size_t(ix) * n;
    const std::size_t before = blocks_.size();
    for (int iy = 0; iy < n; iy += block_) {
      bool any = false;
      for (int k = 0; k < block_; ++k) any |= needed_rows[plane_first + iy + k] != 0;
      if (any) blocks_.push_back(plane_first + iy);
    }
    if (blocks_.size() > before) planes_.push_back(ix);
  }
  const double planes = double(planes_.size()) / n;
  const double rows = planes_.empty() ? 0.0 : double(blocks_.size() * block_) / (double(planes_.size()) * n);
  return planes * (1.0 + rows) / 2.0 <= worth_it_below;
}

void PrunedInverse::inverse(double* a) const {
  auto* c = reinterpret_cast<fftw_complex*>(a);
  fftw_execute_dft(x_pass_, c, c);
  const std::size_t plane = std::size_t(grid_.n) * grid_.nz_complex;
  const long planes = long(planes_.size()), blocks = long(blocks_.size());
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static)
    for (long p = 0; p < planes; ++p) {
      fftw_complex* first = c + std::size_t(planes_[std::size_t(p)]) * plane;
      fftw_execute_dft(y_pass_, first, first);
    }
#pragma omp for schedule(static)
    for (long b = 0; b < blocks; ++b) {
      double* row = a + blocks_[std::size_t(b)] * grid_.nz_pad;
      fftw_execute_dft_c2r(z_pass_, reinterpret_cast<fftw_complex*>(row), row);
    }
  }
}

}  // namespace ghostflow::sim
