#pragma once
// A Stokes solve's 3D real transforms (the padded layout of PeriodicGrid) pruned to the (x, y)
// rows the membrane touches: its forces are zero elsewhere, and only the interpolation reads the
// velocity, on those same rows (about a third of the rows of a sphere in a 4a box). Each is done
// as three passes of 1D transforms instead of FFTW's 3D plan:
//   forward (r2c, out of place):  z only in the blocks of rows holding a touched row (the others
//     set to zero), y only in the x-planes holding one (the others set to zero), x everywhere;
//   inverse (c2r, in place):      x everywhere, y only in those planes, z only in those blocks,
//     the other values left half-transformed.
// Measured against FFTW's own 3D plans on two threads: the forward 0.73-0.89 of its time with
// 56 % of the planes touched (64^3), 0.65-0.76 at 128^3; the inverse 0.8 (64^3) and 0.5 (30 % of
// the planes, 128^3); but the inverse 1.2 with every plane touched, so worth_it() says when to
// use them (the full plans otherwise).
#include "sim/fluid/periodic_grid.hpp"
#include "sim/scene.hpp"

#include <fftw3.h>

#include <cstdint>
#include <vector>

namespace ghostflow::sim {

class PrunedTransforms {
 public:
  // Plans on `real_sample` and `complex_sample` (two arrays of g.real_size() doubles, aligned like
  // the ones they will transform; their contents are kept).
  PrunedTransforms(const PeriodicGrid& g, double* real_sample, double* complex_sample, FftPlanning planning,
                   int threads);
  ~PrunedTransforms();
  PrunedTransforms(const PrunedTransforms&) = delete;
  PrunedTransforms& operator=(const PrunedTransforms&) = delete;

  // Takes the touched rows (row ix * N + iy non-zero) and says whether the pruned transforms are
  // worth it for them; if so, forward() and inverse() then prune to exactly those rows.
  bool worth_it(const std::vector<std::uint8_t>& rows);
  // The forward transform of `in` (zero outside the rows) into `out`; `in` is left as it was.
  void forward(const double* in, double* out) const;
  // The inverse transform of `a` in place, valid on the rows.
  void inverse(double* a) const;

 private:
  PeriodicGrid grid_;
  int threads_;
  int block_ = 1;  // rows per z-pass call (divides N)
  // x-passes over all columns with FFTW's threads; y-passes over one x-plane and z-passes over one
  // block of rows, one thread each.
  fftw_plan x_forward_ = nullptr, y_forward_ = nullptr, z_forward_ = nullptr;
  fftw_plan x_inverse_ = nullptr, y_inverse_ = nullptr, z_inverse_ = nullptr;
  std::vector<std::uint8_t> plane_touched_;  // per x-plane
  std::vector<int> planes_;                  // the touched x-planes
  std::vector<std::size_t> blocks_;          // first rows (ix * N + iy) of the touched blocks
  std::vector<std::size_t> empty_blocks_;    // first rows of the untouched blocks of touched planes
};

}  // namespace ghostflow::sim
