#pragma once
// One forward (r2c) and one inverse (c2r) in-place 3D plan of an N^3 grid, made once and applied to
// any equally aligned padded array through FFTW's new-array execute functions.
#include "periodic_grid.hpp"
#include "scene.hpp"

#include <fftw3.h>

namespace ghostflow::sim {

class FftPair {
 public:
  FftPair(const PeriodicGrid& g, double* sample, FftPlanning planning, int threads);
  ~FftPair();
  FftPair(const FftPair&) = delete;
  FftPair& operator=(const FftPair&) = delete;
  void forward(double* a) const {
    fftw_execute_dft_r2c(fwd_, a, reinterpret_cast<fftw_complex*>(a));
  }
  void inverse(double* a) const {
    fftw_execute_dft_c2r(inv_, reinterpret_cast<fftw_complex*>(a), a);
  }

 private:
  fftw_plan fwd_ = nullptr;
  fftw_plan inv_ = nullptr;
};

}  // namespace ghostflow::sim
