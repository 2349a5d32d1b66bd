#pragma once
// Geometry of the periodic fluid grid: N^3 nodes at x = i h, h = L/N, stored in FFTW's in-place
// real-to-complex layout (x slowest, z fastest, z padded to 2(N/2+1) reals).
#include <cstddef>

namespace ghostflow::sim {

// The coarsest grid spacing a job may have, in units of a: past it the kernel's support (4 h)
// spans twice the capsule's diameter and the membrane is not resolved at all; no accuracy claim
// could be made for it.
constexpr double max_grid_spacing = 1.0;

struct PeriodicGrid {
  int n = 0;         // nodes per side
  double box = 0;    // side length L
  double h = 0;      // spacing L/N
  int nz_pad = 0;    // padded length of the z dimension in reals: 2 (N/2 + 1)
  int nz_complex = 0;  // N/2 + 1

  PeriodicGrid() = default;
  PeriodicGrid(int n_, double box_)
      : n(n_), box(box_), h(box_ / n_), nz_pad(2 * (n_ / 2 + 1)), nz_complex(n_ / 2 + 1) {}

  std::size_t real_size() const { return std::size_t(n) * n * nz_pad; }
  std::size_t complex_size() const { return std::size_t(n) * n * nz_complex; }
  std::size_t at(int ix, int iy, int iz) const {
    return (std::size_t(ix) * n + iy) * nz_pad + iz;
  }
  std::size_t mode(int kx, int ky, int kz) const {
    return (std::size_t(kx) * n + ky) * nz_complex + kz;
  }
  int wrap(int i) const {
    const int r = i % n;
    return r < 0 ? r + n : r;
  }
};

}  // namespace ghostflow::sim
