#include "sim/coupling/ib_coupling.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace ghostflow::sim {

IbCoupling::IbCoupling(const PeriodicGrid& g, KernelType kernel, int threads)
    : grid_(g), kernel_(kernel), threads_(threads) {
  while ((g.n + (1 << block_shift_) - 1) >> block_shift_ > 64) ++block_shift_;
  located_blocks_.assign(std::size_t(g.n) * g.n, 0);
  covered_rows_.assign(std::size_t(g.n) * g.n, 0);
  earlier_blocks_.assign(std::size_t(g.n) * g.n, 0);
  const int nslab = std::max(1, g.n / 4);
  slab_begin_.assign(nslab + 1, 0);
  if (nslab < 2) {
    colours_ = {{0}};
  } else {
    colours_.resize(nslab % 2 == 0 ? 2 : 3);
    for (int s = 0; s < nslab; ++s) {
      // With an odd count the last slab would share a colour with slab 0 across the periodic seam.
      const int c = (nslab % 2 == 1 && s == nslab - 1) ? 2 : s % 2;
      colours_[c].push_back(s);
    }
  }
}

void IbCoupling::locate(const Positions& x) {
  const PeriodicGrid& g = grid_;
  const std::size_t nn = x.size();
  const double inv_h = 1.0 / g.h;
  base_.resize(nn);
  // The first cell of each node's stencil per axis, as kernel_weights() finds it: one modulo per
  // axis (positions are unwrapped and may lie far outside the box).
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t n = 0; n < nn; ++n)
    for (int d = 0; d < 3; ++d) base_[n][d] = g.wrap(int(std::floor(x[n][d] * inv_h)) - 1);
  // Counting sort of the nodes by x-slab, and the z-blocks each node's first row will be written
  // in (those of its first and last z-cell: the same block, consecutive ones, or across the seam).
  const int nslab = int(slab_begin_.size()) - 1;
  std::fill(slab_begin_.begin(), slab_begin_.end(), 0);
  for (std::size_t r = 0; r < located_blocks_.size(); ++r) {
    earlier_blocks_[r] |= located_blocks_[r];
    located_blocks_[r] = 0;
  }
  for (const auto& b : base_) {
    ++slab_begin_[std::min(b[0] / 4, nslab - 1) + 1];
    const int last_z = b[2] + 3 < g.n ? b[2] + 3 : b[2] + 3 - g.n;
    located_blocks_[std::size_t(b[0]) * g.n + b[1]] |=
        (std::uint64_t(1) << (b[2] >> block_shift_)) | (std::uint64_t(1) << (last_z >> block_shift_));
  }
  for (int s = 0; s < nslab; ++s) slab_begin_[s + 1] += slab_begin_[s];
  // A stencil whose first row is (ix, iy) covers the 4 x 4 rows from it, wrapping.
  std::fill(covered_rows_.begin(), covered_rows_.end(), 0);
  for (int ix = 0; ix < g.n; ++ix)
    for (int iy = 0; iy < g.n; ++iy) {
      if (located_blocks_[std::size_t(ix) * g.n + iy] == 0) continue;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) covered_rows_[std::size_t((ix + a) % g.n) * g.n + (iy + b) % g.n] = 1;
    }
  order_.resize(nn);
  slab_fill_.assign(slab_begin_.begin(), slab_begin_.end() - 1);
  for (std::size_t n = 0; n < nn; ++n) order_[slab_fill_[std::min(base_[n][0] / 4, nslab - 1)]++] = int(n);
  st_.resize(nn);
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    fill_stencils(nn * me / threads, nn * (me + 1) / threads, x);
  }
}

namespace {

// The four 1D weights of coordinate s (in cells), for first cell floor(s) - 1: the
// cosine kernel branch-free (quarter_turn_sincos), so that the stencil loop vectorises across
// nodes; Peskin's kernel as kernel_weights() computes it.
template <KernelType K>
[[gnu::always_inline]] inline void weights_of(double s, double& w0, double& w1, double& w2, double& w3) {
  if constexpr (K == KernelType::cosine) {
    const double f = s - std::floor(s);
    double sn, c;
    quarter_turn_sincos(f, sn, c);
    w0 = 0.25 * (1.0 - sn);
    w1 = 0.25 * (1.0 + c);
    w2 = 0.25 * (1.0 + sn);
    w3 = 0.25 * (1.0 - c);
  } else {
    const Weights1D k = kernel_weights(K, s);
    w0 = k.w[0], w1 = k.w[1], w2 = k.w[2], w3 = k.w[3];
  }
}

// The stencils of slots [begin, end) in blocks: the scaled coordinates gathered into a small
// array, the weights computed across the block's nodes (a loop that vectorises), then written
// into the stencils.
template <KernelType K, class Stencil>
[[gnu::always_inline]] inline void fill_range(std::size_t begin, std::size_t end, const int* __restrict order,
                                              const std::array<int, 3>* __restrict base, const Vec3* __restrict x,
                                              double inv_h, Stencil* __restrict st) {
  constexpr std::size_t B = 32;
  alignas(32) double c[3][B] = {}, w[3][4][B];  // initialised: a short last block computes lanes it discards
  for (std::size_t k0 = begin; k0 < end; k0 += B) {
    const std::size_t m = std::min(B, end - k0);
    for (std::size_t j = 0; j < m; ++j)
      for (int d = 0; d < 3; ++d) c[d][j] = x[order[k0 + j]][d] * inv_h;
#pragma omp simd
    for (std::size_t j = 0; j < B; ++j) {
      weights_of<K>(c[0][j], w[0][0][j], w[0][1][j], w[0][2][j], w[0][3][j]);
      weights_of<K>(c[1][j], w[1][0][j], w[1][1][j], w[1][2][j], w[1][3][j]);
      weights_of<K>(c[2][j], w[2][0][j], w[2][1][j], w[2][2][j], w[2][3][j]);
    }
    for (std::size_t j = 0; j < m; ++j) {
      Stencil& s = st[k0 + j];
      const int node = order[k0 + j];
      s.node = node;
      for (int d = 0; d < 3; ++d) s.first[d] = base[node][d];
      for (int q = 0; q < 4; ++q) {
        s.wx[q] = w[0][q][j];
        s.wy[q] = w[1][q][j];
        s.wz[q] = w[2][q][j];
      }
    }
  }
}

}  // namespace

void IbCoupling::fill_stencils(std::size_t begin, std::size_t end, const Positions& x) {
  const PeriodicGrid& g = grid_;
  if (kernel_ == KernelType::cosine)
    fill_range<KernelType::cosine>(begin, end, order_.data(), base_.data(), x.data(), 1.0 / g.h, st_.data());
  else
    fill_range<KernelType::peskin4>(begin, end, order_.data(), base_.data(), x.data(), 1.0 / g.h, st_.data());
}

void IbCoupling::zero_touched(double* fx, double* fy, double* fz) {
  const PeriodicGrid& g = grid_;
  const int n = g.n, block = 1 << block_shift_;
#pragma omp parallel num_threads(threads_)
  {
    // Row (ix, iy) is covered by the stencils whose first row is one of the 4 x 4 rows at or
    // before it (periodically).
#pragma omp for schedule(static)
    for (int ix = 0; ix < n; ++ix)
      for (int iy = 0; iy < n; ++iy) {
        std::uint64_t marks = 0;
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) {
            const std::size_t r = std::size_t((ix - a + n) % n) * n + (iy - b + n) % n;
            marks |= located_blocks_[r] | earlier_blocks_[r];
          }
        const std::size_t row = g.at(ix, iy, 0);
        for (std::uint64_t m = marks; m != 0; m &= m - 1) {
          const int z0 = std::countr_zero(m) * block, z1 = std::min(z0 + block, n);
          std::fill(fx + row + z0, fx + row + z1, 0.0);
          std::fill(fy + row + z0, fy + row + z1, 0.0);
          std::fill(fz + row + z0, fz + row + z1, 0.0);
        }
      }
    // Every row has read the marks (the barrier of the loop above): the earlier stencils' writes
    // are gone; the current ones may spread again.
#pragma omp for schedule(static)
    for (std::size_t r = 0; r < earlier_blocks_.size(); ++r) earlier_blocks_[r] = 0;
  }
}

void IbCoupling::interpolate_profile_y(const std::vector<double>& profile,
                                       std::vector<double>& out) const {
  out.resize(st_.size());
  const int n = grid_.n;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (const Stencil& s : st_) {
    double v = 0;
    for (int b = 0; b < 4; ++b) v += s.wy[b] * profile[s.first[1] + b < n ? s.first[1] + b : s.first[1] + b - n];
    out[s.node] = v;
  }
}

void IbCoupling::spread(const std::vector<Vec3>& force, FluidSolver& fluid) const {
  spread(force, fluid.force(0), fluid.force(1), fluid.force(2));
}

void IbCoupling::spread(const std::vector<Vec3>& force, double* __restrict fx,
                        double* __restrict fy, double* __restrict fz) const {
  const double inv_h3 = 1.0 / (grid_.h * grid_.h * grid_.h);
  for (const auto& colour : colours_) {
#pragma omp parallel for num_threads(threads_) schedule(dynamic)
    for (std::size_t c = 0; c < colour.size(); ++c) {
      const int s = colour[c];
      spread_nodes(st_.data() + slab_begin_[s], st_.data() + slab_begin_[s + 1], layout(), force.data(), inv_h3, fx, fy,
                   fz);
    }
  }
}

namespace {

// Four doubles, one z-row of a stencil: an AVX2 register in the x86-64-v3 clones, two SSE
// registers in the baseline ones (GCC's vector extension lowers it to what the target has).
// These helpers are always inlined, so the ABI of passing such a vector (what -Wpsabi warns of
// at every use in the baseline clones) never applies: the warning is off from here to the end.
using Row4 = double __attribute__((vector_size(32)));

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
[[gnu::always_inline]] inline Row4 load_row(const double* p) {
  Row4 v;
  std::memcpy(&v, p, sizeof v);  // unaligned
  return v;
}

[[gnu::always_inline]] inline void store_row(double* p, Row4 v) { std::memcpy(p, &v, sizeof v); }

// A stencil's wrapped x-plane and y-row offsets and z-indices.
struct StencilIndices {
  int ox[4], oy[4], iz[4];
  bool contiguous;  // the four z-cells are consecutive (the stencil does not wrap in z)
};

template <class Stencil, class Layout>
[[gnu::always_inline]] inline StencilIndices indices_of(const Stencil& s, Layout g) {
  StencilIndices i;
  for (int q = 0; q < 4; ++q) {
    const int x = s.first[0] + q, y = s.first[1] + q, z = s.first[2] + q;
    i.ox[q] = (x < g.n ? x : x - g.n) * g.sx;
    i.oy[q] = (y < g.n ? y : y - g.n) * g.sy;
    i.iz[q] = z < g.n ? z : z - g.n;
  }
  i.contiguous = s.first[2] + 3 < g.n;
  return i;
}

}  // namespace

void IbCoupling::spread_nodes(const Stencil* begin, const Stencil* end, Layout grid, const Vec3* force, double inv_h3,
                              double* __restrict fx, double* __restrict fy, double* __restrict fz) {
  for (const Stencil* sp = begin; sp != end; ++sp) {
    const Stencil& s = *sp;
    const Vec3& F = force[s.node];
    // The z weights times the force, shared by all 16 (x, y) rows of the stencil, then the
    // tensor product one axis at a time.
    const Row4 wz = load_row(s.wz) * inv_h3;
    const Row4 gx = wz * F.x(), gy = wz * F.y(), gz = wz * F.z();
    // Most stencils do not wrap in z: their four z-cells are consecutive, one 4-wide update per
    // (x, y) row and component. The others take the indexed path.
    const StencilIndices ix = indices_of(s, grid);
    for (int a = 0; a < 4; ++a) {
      const Row4 ax = s.wx[a] * gx, ay = s.wx[a] * gy, az = s.wx[a] * gz;
      for (int b = 0; b < 4; ++b) {
        const Row4 rx = s.wy[b] * ax, ry = s.wy[b] * ay, rz = s.wy[b] * az;
        const std::size_t row = std::size_t(ix.ox[a] + ix.oy[b]);
        if (ix.contiguous) {
          double *px = fx + row + ix.iz[0], *py = fy + row + ix.iz[0], *pz = fz + row + ix.iz[0];
          store_row(px, load_row(px) + rx);
          store_row(py, load_row(py) + ry);
          store_row(pz, load_row(pz) + rz);
        } else {
          for (int k = 0; k < 4; ++k) {
            const std::size_t j = row + ix.iz[k];
            fx[j] += rx[k];
            fy[j] += ry[k];
            fz[j] += rz[k];
          }
        }
      }
    }
  }
}

void IbCoupling::interpolate(const FluidSolver& fluid, std::vector<Vec3>& u) const {
  interpolate(fluid.velocity(0), fluid.velocity(1), fluid.velocity(2), u);
}

void IbCoupling::interpolate(const double* __restrict ux, const double* __restrict uy,
                             const double* __restrict uz, std::vector<Vec3>& u) const {
  u.resize(st_.size());
  const std::size_t n = st_.size();
  // One contiguous range of stencils per thread, as a static schedule would give.
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    interpolate_nodes(st_.data() + n * me / threads, st_.data() + n * (me + 1) / threads, layout(), ux, uy, uz,
                      u.data());
  }
}

void IbCoupling::interpolate_nodes(const Stencil* begin, const Stencil* end, Layout grid, const double* __restrict ux,
                                   const double* __restrict uy, const double* __restrict uz, Vec3* u) {
  for (const Stencil* sp = begin; sp != end; ++sp) {
    const Stencil& s = *sp;
    // The tensor product contracted one axis at a time on 4-wide z-rows: y within each x-plane,
    // then x, then z once (one horizontal sum per component per node). Independent sums per
    // x-plane keep the chains of dependent multiply-adds short.
    const StencilIndices ix = indices_of(s, grid);
    Row4 vx = {0, 0, 0, 0}, vy = {0, 0, 0, 0}, vz = {0, 0, 0, 0};
    for (int a = 0; a < 4; ++a) {
      Row4 px = {0, 0, 0, 0}, py = {0, 0, 0, 0}, pz = {0, 0, 0, 0};
      for (int b = 0; b < 4; ++b) {
        const std::size_t row = std::size_t(ix.ox[a] + ix.oy[b]);
        Row4 rx, ry, rz;
        if (ix.contiguous) {
          rx = load_row(ux + row + ix.iz[0]);
          ry = load_row(uy + row + ix.iz[0]);
          rz = load_row(uz + row + ix.iz[0]);
        } else {
          for (int c = 0; c < 4; ++c) {
            const std::size_t i = row + ix.iz[c];
            rx[c] = ux[i], ry[c] = uy[i], rz[c] = uz[i];
          }
        }
        px += s.wy[b] * rx;
        py += s.wy[b] * ry;
        pz += s.wy[b] * rz;
      }
      vx += s.wx[a] * px;
      vy += s.wx[a] * py;
      vz += s.wx[a] * pz;
    }
    const Row4 wz = load_row(s.wz), tx = vx * wz, ty = vy * wz, tz = vz * wz;
    u[s.node] = Vec3((tx[0] + tx[1]) + (tx[2] + tx[3]), (ty[0] + ty[1]) + (ty[2] + ty[3]),
                     (tz[0] + tz[1]) + (tz[2] + tz[3]));
  }
}

}  // namespace ghostflow::sim

#pragma GCC diagnostic pop
