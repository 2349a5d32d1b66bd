#pragma once
#include <cstddef>
#include <utility>

namespace ghostflow::sim {

// RAII owner of one padded real array allocated with fftw_malloc (aligned for SIMD plans).
class FftwBuffer {
 public:
  explicit FftwBuffer(std::size_t n_doubles);
  ~FftwBuffer();
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  double* data() { return p_; }
  const double* data() const { return p_; }
  // Exchanges the arrays (a solver swapping its state with its end-of-step fields).
  friend void swap(FftwBuffer& a, FftwBuffer& b) noexcept {
    std::swap(a.p_, b.p_);
    std::swap(a.n_, b.n_);
  }
  std::size_t size() const { return n_; }

 private:
  double* p_ = nullptr;
  std::size_t n_ = 0;
};

}  // namespace ghostflow::sim
