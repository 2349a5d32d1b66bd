#pragma once
// One forward (r2c) and one inverse (c2r) 3D plan of an N^3 grid, made once and applied to any
// equally aligned arrays through FFTW's new-array execute functions. Both sides use the padded
// real layout of PeriodicGrid. The forward transform is in place when the real and complex
// samples are the same array, out of place otherwise (then it leaves its input intact, which lets
// a Stokes solver clear only the part of the force array the membrane touched). The inverse is
// always in place on the complex array.
#include "sim/fluid/periodic_grid.hpp"
#include "sim/scene.hpp"

#include <fftw3.h>

namespace ghostflow::sim {

class FftPair {
 public:
  FftPair(const PeriodicGrid& g, double* real_sample, double* complex_sample, FftPlanning planning,
          int threads);
  FftPair(const PeriodicGrid& g, double* sample, FftPlanning planning, int threads)
      : FftPair(g, sample, sample, planning, threads) {}
  ~FftPair();
  FftPair(const FftPair&) = delete;
  FftPair& operator=(const FftPair&) = delete;
  void forward(double* in, double* out) const {
    fftw_execute_dft_r2c(fwd_, in, reinterpret_cast<fftw_complex*>(out));
  }
  void forward(double* a) const { forward(a, a); }
  void inverse(double* a) const {
    fftw_execute_dft_c2r(inv_, reinterpret_cast<fftw_complex*>(a), a);
  }

 private:
  fftw_plan fwd_ = nullptr;
  fftw_plan inv_ = nullptr;
};

}  // namespace ghostflow::sim
