#pragma once
// Immersed-boundary coupling: spreading node forces to the grid, f(x) = sum_n F_n D_h(x - X_n)
// (weights / h^3), and interpolating grid velocity to nodes, U_n = sum_x u(x) h^3 D_h(x - X_n)
// (weights). Both use the same cached tensor-product weights, so they are exact adjoints:
// h^3 <spread(F), u>_grid = <F, interp(u)>_nodes to round-off. Node positions are not wrapped;
// grid indices are.
#include "sim/coupling/delta_kernel.hpp"
#include "sim/fluid/fluid_solver.hpp"
#include "sim/target_clones.hpp"
#include "sim/types.hpp"

#include <array>
#include <cstdint>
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
  // Zeroes every grid value that the current stencils, and those located before them since the
  // last call, can have written (the z-blocks of the (x, y) rows they cover): after a spread, this
  // returns the force arrays to zero at a fraction of the cost of clearing the whole grid, or the
  // bounding box of the membrane.
  void zero_touched(double* fx, double* fy, double* fz);
  void interpolate(const FluidSolver& fluid, std::vector<Vec3>& u) const;
  // The (x, y) rows the current stencils cover (row ix * N + iy non-zero): where spread() writes
  // and interpolate() reads: where a fluid solver finds forces and must give velocity.
  const std::vector<std::uint8_t>& covered_rows() const { return covered_rows_; }
  void interpolate(const double* ux, const double* uy, const double* uz, std::vector<Vec3>& u) const;

  // Interpolates a field that varies only along y (the force-plane saw-tooth), given on the grid
  // planes j = 0..N-1, at the located nodes: the x and z weights sum to one and drop out.
  void interpolate_profile_y(const std::vector<double>& profile, std::vector<double>& out) const;

  KernelType kernel() const { return kernel_; }
  const PeriodicGrid& grid() const { return grid_; }

 public:
  // One node's stencil: its first grid cell per axis (wrapped; the other three follow, wrapping
  // at most once) and the 1D kernel weights. 112 bytes: the kernels derive the indices rather
  // than read them, as the stencils of a whole mesh do not stay in cache between two uses.
  struct Stencil {
    int node;
    int first[3];
    double wx[4], wy[4], wz[4];
  };
  // The grid's index arithmetic as the kernels need it: side n, and the strides of x and y.
  struct Layout {
    int n, sx, sy;
  };

 private:
  // The per-node kernels of spread and interpolate, compiled twice (target_clones): for the
  // baseline the project builds for, and for x86-64-v3 (AVX2, FMA), chosen once at load time by
  // what the CPU supports. The z-rows of a stencil are 4 doubles: one AVX2 register.
  GHOSTFLOW_TARGET_CLONES static void spread_nodes(
      const Stencil* begin, const Stencil* end, Layout grid, const Vec3* force, double inv_h3, double* fx, double* fy,
      double* fz);
  GHOSTFLOW_TARGET_CLONES static void interpolate_nodes(
      const Stencil* begin, const Stencil* end, Layout grid, const double* ux, const double* uy, const double* uz,
      Vec3* u);
  Layout layout() const { return {grid_.n, grid_.n * grid_.nz_pad, grid_.nz_pad}; }
  // The weights of the nodes in stencil slots [begin, end) (slot k holds node order_[k]),
  // vectorised across nodes and compiled twice like the kernels.
  GHOSTFLOW_TARGET_CLONES void fill_stencils(std::size_t begin, std::size_t end, const Positions& x);

  PeriodicGrid grid_;
  KernelType kernel_;
  int threads_;
  // Stencils in slab order: nodes grouped by x-slab of 4 cells, so that spreading walks memory
  // in order and slabs of the same colour never touch the same grid node (each colour is spread
  // in parallel without atomics). Slab s holds slots [slab_begin_[s], slab_begin_[s + 1]).
  std::vector<Stencil> st_;
  std::vector<int> order_, slab_begin_, slab_fill_;  // slab_fill_: the counting sort's cursors
  std::vector<std::array<int, 3>> base_;  // each node's first stencil cell per axis, wrapped
  // Per (x, y) row, the z-blocks of the stencils whose first cell lies in that row, one bit per
  // block (cells b << block_shift_ .. ((b + 1) << block_shift_) - 1): blocks of 4 cells, or more
  // where N/4 would exceed a word's 64 bits. A stencil covers the 4 x 4 rows from its first one,
  // which zero_touched() expands. `located_blocks_`: the current stencils (they may spread again
  // after a clear: an implicit step's products); `earlier_blocks_`: stencils located before
  // them whose writes have not been cleared yet.
  std::vector<std::uint64_t> located_blocks_, earlier_blocks_;
  std::vector<std::uint8_t> covered_rows_;
  int block_shift_ = 2;
  std::vector<std::vector<int>> colours_;  // slab ids per colour
};

}  // namespace ghostflow::sim
