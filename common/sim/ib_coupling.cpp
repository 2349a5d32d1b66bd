#include "ib_coupling.hpp"

#include <omp.h>

namespace ghostflow::sim {

IbCoupling::IbCoupling(const PeriodicGrid& g, KernelType kernel, int threads)
    : grid_(g), kernel_(kernel), threads_(threads) {
  const int nslab = std::max(1, g.n / 4);
  slabs_.resize(nslab);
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
  st_.resize(x.size());
  const double inv_h = 1.0 / g.h;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t n = 0; n < x.size(); ++n) {
    Stencil& s = st_[n];
    const Weights1D wx = kernel_weights(kernel_, x[n].x() * inv_h);
    const Weights1D wy = kernel_weights(kernel_, x[n].y() * inv_h);
    const Weights1D wz = kernel_weights(kernel_, x[n].z() * inv_h);
    // One modulo per axis (positions are unwrapped and may lie far outside the box), then the
    // four consecutive indices wrap at most once.
    const int bx = g.wrap(wx.i0), by = g.wrap(wy.i0), bz = g.wrap(wz.i0);
    for (int m = 0; m < 4; ++m) {
      s.ix[m] = bx + m < g.n ? bx + m : bx + m - g.n;
      s.iy[m] = by + m < g.n ? by + m : by + m - g.n;
      s.iz[m] = bz + m < g.n ? bz + m : bz + m - g.n;
      s.wx[m] = wx.w[m];
      s.wy[m] = wy.w[m];
      s.wz[m] = wz.w[m];
    }
  }
  for (auto& s : slabs_) s.clear();
  const int nslab = int(slabs_.size());
  std::vector<char> mx(g.n, 0), my(g.n, 0), mz(g.n, 0);
  for (std::size_t n = 0; n < x.size(); ++n) {
    const Stencil& s = st_[n];
    slabs_[std::min(s.ix[0] / 4, nslab - 1)].push_back(int(n));
    for (int m = 0; m < 4; ++m) mx[s.ix[m]] = my[s.iy[m]] = mz[s.iz[m]] = 1;
  }
  auto indices = [](const std::vector<char>& mask, std::vector<int>& out) {
    out.clear();
    for (int i = 0; i < int(mask.size()); ++i)
      if (mask[i]) out.push_back(i);
  };
  indices(mx, touched_x_);
  indices(my, touched_y_);
  indices(mz, touched_z_);
}

void IbCoupling::zero_touched(double* fx, double* fy, double* fz) const {
  const PeriodicGrid& g = grid_;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t a = 0; a < touched_x_.size(); ++a)
    for (int iy : touched_y_) {
      const std::size_t row = g.at(touched_x_[a], iy, 0);
      for (int iz : touched_z_) fx[row + iz] = fy[row + iz] = fz[row + iz] = 0.0;
    }
}

void IbCoupling::interpolate_profile_y(const std::vector<double>& profile,
                                       std::vector<double>& out) const {
  out.resize(st_.size());
  for (std::size_t n = 0; n < st_.size(); ++n) {
    const Stencil& s = st_[n];
    out[n] = s.wy[0] * profile[s.iy[0]] + s.wy[1] * profile[s.iy[1]] + s.wy[2] * profile[s.iy[2]] +
             s.wy[3] * profile[s.iy[3]];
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
      const auto& slab = slabs_[colour[c]];
      spread_nodes(slab.data(), slab.size(), st_.data(), force.data(), inv_h3, grid_, fx, fy, fz);
    }
  }
}

void IbCoupling::spread_nodes(const int* nodes, std::size_t count, const Stencil* stencils, const Vec3* force,
                              double inv_h3, const PeriodicGrid& g, double* __restrict fx, double* __restrict fy,
                              double* __restrict fz) {
  for (std::size_t i = 0; i < count; ++i) {
    const int n = nodes[i];
    const Stencil& s = stencils[n];
    // The z weights times the force, shared by all 16 (x, y) rows of the stencil.
    double gx[4], gy[4], gz[4];
    for (int k = 0; k < 4; ++k) {
      const double w = s.wz[k] * inv_h3;
      gx[k] = w * force[n].x();
      gy[k] = w * force[n].y();
      gz[k] = w * force[n].z();
    }
    // Most stencils do not wrap in z: their four z-cells are consecutive, and the 4-wide
    // updates of each (x, y) row vectorise. The others take the indexed path.
    const bool contiguous = s.iz[3] == s.iz[0] + 3;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const double wab = s.wx[a] * s.wy[b];
        const std::size_t row = g.at(s.ix[a], s.iy[b], 0);
        if (contiguous) {
          double* __restrict px = fx + row + s.iz[0];
          double* __restrict py = fy + row + s.iz[0];
          double* __restrict pz = fz + row + s.iz[0];
#pragma omp simd
          for (int k = 0; k < 4; ++k) {
            px[k] += wab * gx[k];
            py[k] += wab * gy[k];
            pz[k] += wab * gz[k];
          }
        } else {
          for (int k = 0; k < 4; ++k) {
            const std::size_t j = row + s.iz[k];
            fx[j] += wab * gx[k];
            fy[j] += wab * gy[k];
            fz[j] += wab * gz[k];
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
  // One contiguous range of nodes per thread, as a static schedule would give.
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    const std::size_t begin = n * me / threads, end = n * (me + 1) / threads;
    interpolate_nodes(begin, end, st_.data(), grid_, ux, uy, uz, u.data());
  }
}

void IbCoupling::interpolate_nodes(std::size_t begin, std::size_t end, const Stencil* stencils, const PeriodicGrid& g,
                                   const double* __restrict ux, const double* __restrict uy,
                                   const double* __restrict uz, Vec3* u) {
  for (std::size_t n = begin; n < end; ++n) {
    const Stencil& s = stencils[n];
    // Sum over z first (per (x, y) row), then weigh the 16 rows: 4-wide loads where the z-cells
    // are consecutive, as in spread.
    const bool contiguous = s.iz[3] == s.iz[0] + 3;
    double vx = 0, vy = 0, vz = 0;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        const std::size_t row = g.at(s.ix[a], s.iy[b], 0);
        double rx = 0, ry = 0, rz = 0;
        if (contiguous) {
          const double* __restrict px = ux + row + s.iz[0];
          const double* __restrict py = uy + row + s.iz[0];
          const double* __restrict pz = uz + row + s.iz[0];
#pragma omp simd reduction(+ : rx, ry, rz)
          for (int c = 0; c < 4; ++c) {
            rx += s.wz[c] * px[c];
            ry += s.wz[c] * py[c];
            rz += s.wz[c] * pz[c];
          }
        } else {
          for (int c = 0; c < 4; ++c) {
            const std::size_t i = row + s.iz[c];
            rx += s.wz[c] * ux[i];
            ry += s.wz[c] * uy[i];
            rz += s.wz[c] * uz[i];
          }
        }
        const double wab = s.wx[a] * s.wy[b];
        vx += wab * rx;
        vy += wab * ry;
        vz += wab * rz;
      }
    }
    u[n] = Vec3(vx, vy, vz);
  }
}

}  // namespace ghostflow::sim
