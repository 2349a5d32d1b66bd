#pragma once
// Immersed-boundary coupling: spreading node forces to the grid, f(x) = sum_n F_n D_h(x - X_n)
// (weights / h^3), and interpolating grid velocity to nodes, U_n = sum_x u(x) h^3 D_h(x - X_n)
// (weights). Both use the same cached tensor-product weights, so they are exact adjoints:
// h^3 <spread(F), u>_grid = <F, interp(u)>_nodes to round-off. Node positions are not wrapped;
// grid indices are.
#include "delta_kernel.hpp"
#include "fluid_solver.hpp"
#include "types.hpp"

#include <vector>

namespace ghostflow::sim {

class IbCoupling {
 public:
  IbCoupling(const PeriodicGrid& g, KernelType kernel, int threads);

  // Computes and caches the kernel weights of every node; spread and interpolate then reuse them
  // until the next call (positions do not move between the two within a step).
  void locate(const Positions& x);
  // Adds the spread node forces to the solver's force arrays.
  void spread(const std::vector<Vec3>& force, FluidSolver& fluid) const;
  void spread(const std::vector<Vec3>& force, double* fx, double* fy, double* fz) const;
  // Zeroes every grid value the located stencils can have written (the product of the touched
  // x, y and z index sets): after a spread, this returns the force arrays to zero at a fraction
  // of the cost of clearing the whole grid.
  void zero_touched(double* fx, double* fy, double* fz) const;
  void interpolate(const FluidSolver& fluid, std::vector<Vec3>& u) const;
  void interpolate(const double* ux, const double* uy, const double* uz, std::vector<Vec3>& u) const;

  // Interpolates a field that varies only along y (the force-plane saw-tooth), given on the grid
  // planes j = 0..N-1, at the located nodes: the x and z weights sum to one and drop out.
  void interpolate_profile_y(const std::vector<double>& profile, std::vector<double>& out) const;

  KernelType kernel() const { return kernel_; }
  const PeriodicGrid& grid() const { return grid_; }

 private:
  struct Stencil {
    int ix[4], iy[4], iz[4];
    double wx[4], wy[4], wz[4];
  };
  // The per-node kernels of spread and interpolate, compiled twice (target_clones): for the
  // baseline the project builds for, and for x86-64-v3 (AVX2, FMA), chosen once at load time by
  // what the CPU supports. The z-rows of a stencil are 4 doubles: one AVX2 register.
  [[gnu::target_clones("arch=x86-64-v3", "default")]] static void spread_nodes(
      const int* nodes, std::size_t count, const Stencil* stencils, const Vec3* force, double inv_h3,
      const PeriodicGrid& g, double* fx, double* fy, double* fz);
  [[gnu::target_clones("arch=x86-64-v3", "default")]] static void interpolate_nodes(
      std::size_t begin, std::size_t end, const Stencil* stencils, const PeriodicGrid& g, const double* ux,
      const double* uy, const double* uz, Vec3* u);
  PeriodicGrid grid_;
  KernelType kernel_;
  int threads_;
  std::vector<Stencil> st_;
  std::vector<int> touched_x_, touched_y_, touched_z_;  // grid indices some stencil covers
  // Nodes grouped by x-slab of 4 cells: slabs of the same colour never touch the same grid node,
  // so each colour is spread in parallel without atomics.
  std::vector<std::vector<int>> slabs_;
  std::vector<std::vector<int>> colours_;  // slab ids per colour
};

}  // namespace ghostflow::sim
