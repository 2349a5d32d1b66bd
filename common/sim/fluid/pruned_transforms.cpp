#include "sim/fluid/pruned_transforms.hpp"

#include "sim/fluid/fft_plans.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace ghostflow::sim {

namespace {

// Above this estimated cost, in units of the full 3D plan's, FFTW's own plans are used. The x-pass
// costs about a third of a full transform whatever is touched; the y- and z-passes, done as
// separate plans, measured about 1.3 times what they cost inside FFTW's 3D plan (the inverse):
// break-even where the touched planes times the mean touched share of their rows' blocks,
// (planes/N)(1 + rows/N)/2, is about 0.75. The bound leaves a margin for the machine's noise.
constexpr double worth_it_below = 0.6;

void destroy(std::initializer_list<fftw_plan> plans) {
  for (fftw_plan p : plans)
    if (p) fftw_destroy_plan(p);
}

}  // namespace

PrunedTransforms::PrunedTransforms(const PeriodicGrid& g, double* real_sample, double* complex_sample,
                                   FftPlanning planning, int threads)
    : grid_(g), threads_(threads), plane_touched_(std::size_t(g.n), 0) {
  for (const int b : {8, 4, 2}) {
    if (g.n % b == 0) {
      block_ = b;
      break;
    }
  }
  fftw_init_threads_once();
  std::lock_guard lock(fftw_planner_mutex());
  // MEASURE planning overwrites the arrays: keep their contents.
  std::vector<double> keep_r(real_sample, real_sample + g.real_size());
  std::vector<double> keep_c(complex_sample, complex_sample + g.real_size());
  fftw_bound_planning_time(planning);
  const unsigned flags = fftw_flags(planning);
  auto* c = reinterpret_cast<fftw_complex*>(complex_sample);
  const int n[1] = {g.n};
  const int column = g.n * g.nz_complex;  // complex values per x-plane: the x-passes' stride
  fftw_plan_with_nthreads(threads);
  x_forward_ = fftw_plan_many_dft(1, n, column, c, nullptr, column, 1, c, nullptr, column, 1, FFTW_FORWARD, flags);
  x_inverse_ = fftw_plan_many_dft(1, n, column, c, nullptr, column, 1, c, nullptr, column, 1, FFTW_BACKWARD, flags);
  // The y- and z-passes run on many planes and blocks at once, one thread each; planes and blocks
  // start at offsets whose alignment may differ from the samples'.
  fftw_plan_with_nthreads(1);
  const unsigned any_alignment = flags | FFTW_UNALIGNED;
  y_forward_ = fftw_plan_many_dft(1, n, g.nz_complex, c, nullptr, g.nz_complex, 1, c, nullptr, g.nz_complex, 1,
                                  FFTW_FORWARD, any_alignment);
  y_inverse_ = fftw_plan_many_dft(1, n, g.nz_complex, c, nullptr, g.nz_complex, 1, c, nullptr, g.nz_complex, 1,
                                  FFTW_BACKWARD, any_alignment);
  z_forward_ = fftw_plan_many_dft_r2c(1, n, block_, real_sample, nullptr, 1, g.nz_pad, c, nullptr, 1, g.nz_complex,
                                      any_alignment | FFTW_PRESERVE_INPUT);
  z_inverse_ = fftw_plan_many_dft_c2r(1, n, block_, c, nullptr, 1, g.nz_complex, complex_sample, nullptr, 1, g.nz_pad,
                                      any_alignment);
  std::memcpy(real_sample, keep_r.data(), keep_r.size() * sizeof(double));
  std::memcpy(complex_sample, keep_c.data(), keep_c.size() * sizeof(double));
  if (!x_forward_ || !y_forward_ || !z_forward_ || !x_inverse_ || !y_inverse_ || !z_inverse_) {
    destroy({x_forward_, y_forward_, z_forward_, x_inverse_, y_inverse_, z_inverse_});
    throw std::runtime_error("FFTW could not create the plans of the pruned transforms");
  }
}

PrunedTransforms::~PrunedTransforms() {
  std::lock_guard lock(fftw_planner_mutex());
  destroy({x_forward_, y_forward_, z_forward_, x_inverse_, y_inverse_, z_inverse_});
}

bool PrunedTransforms::worth_it(const std::vector<std::uint8_t>& rows) {
  const int n = grid_.n;
  planes_.clear();
  blocks_.clear();
  empty_blocks_.clear();
  for (int ix = 0; ix < n; ++ix) {
    const std::size_t plane_first = std::size_t(ix) * n;
    const std::size_t touched_before = blocks_.size(), empty_before = empty_blocks_.size();
    for (int iy = 0; iy < n; iy += block_) {
      bool any = false;
      for (int k = 0; k < block_; ++k) any |= rows[plane_first + iy + k] != 0;
      (any ? blocks_ : empty_blocks_).push_back(plane_first + iy);
    }
    plane_touched_[std::size_t(ix)] = blocks_.size() > touched_before;
    if (plane_touched_[std::size_t(ix)]) planes_.push_back(ix);
    else empty_blocks_.resize(empty_before);  // a whole untouched plane is cleared at once
  }
  const double planes = double(planes_.size()) / n;
  const double rows_share = planes_.empty() ? 0.0 : double(blocks_.size() * block_) / (double(planes_.size()) * n);
  return planes * (1.0 + rows_share) / 2.0 <= worth_it_below;
}

void PrunedTransforms::forward(const double* in, double* out) const {
  auto* c = reinterpret_cast<fftw_complex*>(out);
  const std::size_t plane = std::size_t(grid_.n) * grid_.nz_pad;  // doubles per x-plane
  const std::size_t block = std::size_t(block_) * grid_.nz_pad;
  const long n = grid_.n, blocks = long(blocks_.size()), empties = long(empty_blocks_.size());
  const long planes = long(planes_.size());
#pragma omp parallel num_threads(threads_)
  {
    // The passes after the z-pass read whole planes, then whole columns: what no touched row
    // fills must be zero. (The three loops write disjoint parts; the z-loop's barrier ends them.)
#pragma omp for schedule(static) nowait
    for (long ix = 0; ix < n; ++ix)
      if (!plane_touched_[std::size_t(ix)]) std::memset(out + std::size_t(ix) * plane, 0, plane * sizeof(double));
#pragma omp for schedule(static) nowait
    for (long b = 0; b < empties; ++b) std::memset(out + empty_blocks_[std::size_t(b)] * grid_.nz_pad, 0, block * sizeof(double));
#pragma omp for schedule(static)
    for (long b = 0; b < blocks; ++b) {
      const std::size_t at = blocks_[std::size_t(b)] * grid_.nz_pad;
      // FFTW_PRESERVE_INPUT: the input is only read.
      fftw_execute_dft_r2c(z_forward_, const_cast<double*>(in + at), reinterpret_cast<fftw_complex*>(out + at));
    }
#pragma omp for schedule(static)
    for (long p = 0; p < planes; ++p) {
      fftw_complex* first = c + std::size_t(planes_[std::size_t(p)]) * n * grid_.nz_complex;
      fftw_execute_dft(y_forward_, first, first);
    }
  }
  fftw_execute_dft(x_forward_, c, c);
}

void PrunedTransforms::inverse(double* a) const {
  auto* c = reinterpret_cast<fftw_complex*>(a);
  fftw_execute_dft(x_inverse_, c, c);
  const std::size_t plane = std::size_t(grid_.n) * grid_.nz_complex;
  const long planes = long(planes_.size()), blocks = long(blocks_.size());
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static)
    for (long p = 0; p < planes; ++p) {
      fftw_complex* first = c + std::size_t(planes_[std::size_t(p)]) * plane;
      fftw_execute_dft(y_inverse_, first, first);
    }
#pragma omp for schedule(static)
    for (long b = 0; b < blocks; ++b) {
      double* row = a + blocks_[std::size_t(b)] * grid_.nz_pad;
      fftw_execute_dft_c2r(z_inverse_, reinterpret_cast<fftw_complex*>(row), row);
    }
  }
}

}  // namespace ghostflow::sim
