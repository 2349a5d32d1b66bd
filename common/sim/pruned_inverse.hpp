#pragma once
// The inverse 3D real transform (c2r, in place, the padded layout of PeriodicGrid) computed only
// where its result is read. Only the interpolation reads a Stokes velocity, on the (x, y) rows
// the membrane's stencils cover: about a third of the rows of a sphere in a 4a box. Done as three
// passes of 1D transforms, x for every (ky, kz) column, then y only in the x-planes holding a
// needed row, then z (c2r) only in the blocks of rows holding one; the other values are left
// half-transformed. Measured against FFTW's own 3D plan on two threads: 0.8 of its time with 56 %
// of the planes needed (64^3), 0.5 with 30 % (128^3), but 1.2 with all of them, so needs() says
// when to use it (the full plan otherwise).
#include "periodic_grid.hpp"
#include "scene.hpp"

#include <fftw3.h>

#include <cstdint>
#include <vector>

namespace ghostflow::sim {

class PrunedInverse {
 public:
  // Plans on `sample` (contents kept), an array of g.real_size() doubles aligned like the ones
  // it will transform.
  PrunedInverse(const PeriodicGrid& g, double* sample, FftPlanning planning, int threads);
  ~PrunedInverse();
  PrunedInverse(const PrunedInverse&) = delete;
  PrunedInverse& operator=(const PrunedInverse&) = delete;

  // Takes the needed rows (row ix * N + iy non-zero: needed) and says whether the pruned
  // transform is worth it for them; if so, inverse() then transforms for exactly those rows.
  bool worth_it(const std::vector<std::uint8_t>& needed_rows);
  // The inverse transform of `a`, valid on the rows of the last worth_it() that said yes.
  void inverse(double* a) const;

 private:
  PeriodicGrid grid_;
  int threads_;
  int block_ = 1;                     // rows per z-pass call (divides N)
  fftw_plan x_pass_ = nullptr;        // all columns, FFTW's threads
  fftw_plan y_pass_ = nullptr;        // one x-plane, one thread
  fftw_plan z_pass_ = nullptr;        // one block of rows, one thread
  std::vector<int> planes_;           // x-planes with a needed row
  std::vector<std::size_t> blocks_;   // first rows (ix * N + iy) of the blocks with a needed row
};

}  // namespace ghostflow::sim
