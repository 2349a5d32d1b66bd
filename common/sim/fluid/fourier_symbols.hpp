#pragma once
// Fourier symbols of the discrete operators, one 1D table per axis (the 3D symbols are sums and
// products of these, so nothing N^3-sized is stored):
//  - finite_difference (Peskin & McQueen): first derivative = central difference, i sin(kh)/h;
//    Laplacian = 3-point stencil, -(4/h^2) sin^2(kh/2) per axis.
//  - spectral: i k and -k^2, with Nyquist modes removed (their derivative is not real).
#include "sim/fluid/periodic_grid.hpp"
#include "sim/scene.hpp"

#include <vector>

namespace ghostflow::sim {

struct AxisSymbols {
  std::vector<double> d;     // derivative symbol / i
  std::vector<double> lap;   // minus the Laplacian symbol (>= 0)
  std::vector<char> keep;    // 0 for modes the solver zeroes (spectral Nyquist)
};

// Symbols for wave indices 0..count-1 of an axis with N nodes (count = N, or N/2+1 for the
// half-length r2c axis).
AxisSymbols axis_symbols(Symbols kind, int n, double h, int count);

}  // namespace ghostflow::sim
