#include "sim/fluid/fftw_buffer.hpp"

#include <fftw3.h>

#include <cstring>
#include <new>

namespace ghostflow::sim {

FftwBuffer::FftwBuffer(std::size_t n_doubles) : n_(n_doubles) {
  p_ = static_cast<double*>(fftw_malloc(sizeof(double) * n_doubles));
  if (!p_) throw std::bad_alloc();
  std::memset(p_, 0, sizeof(double) * n_doubles);
}

FftwBuffer::~FftwBuffer() { fftw_free(p_); }

}  // namespace ghostflow::sim
