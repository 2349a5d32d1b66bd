#include "elastic_fem.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {
namespace {

using Mat32 = Eigen::Matrix<double, 3, 2>;

// Deformation of one element: F (3x2), C = F^T F, and its two invariants.
struct ElementStrain {
  Mat32 F;
  Eigen::Matrix2d C;
  double I, J;
};

ElementStrain strain_of(const Positions& x, const Triangle& t, const Eigen::Matrix2d& Dm_inv) {
  Mat32 Ds;
  Ds.col(0) = x[t[1]] - x[t[0]];
  Ds.col(1) = x[t[2]] - x[t[0]];
  ElementStrain s;
  s.F = Ds * Dm_inv;
  s.C = s.F.transpose() * s.F;
  s.I = s.C.trace();
  s.J = std::sqrt(std::abs(s.C.determinant()));  // det C >= 0 but for round-off; abs has no branch
  return s;
}

Eigen::Matrix2d adjugate(const Eigen::Matrix2d& C) {
  Eigen::Matrix2d a;
  a << C(1, 1), -C(0, 1), -C(1, 0), C(0, 0);
  return a;
}

// The energy gradient rows of elements [begin, end) under law L, written out entry by entry so
// that the loop vectorises across elements (one element per lane). With Q = 2 W_I I + c adj(C),
// c = W_J / J, the first Piola stress is P = F Q, and the rows of vertices 1 and 2 are the
// columns of A0 P Dm^-T = F M with the 2x2 M = A0 Q Dm^-T; vertex 0's row is minus their sum.
// `x` is the run's node coordinates (3 per node), o0..o2 the offsets 3 node of each element's
// vertices; rows go to g{x,y,z}[v * np + e].
template <LawType L>
[[gnu::always_inline]] inline void gradient_rows(std::size_t begin, std::size_t end, const ElasticFem::Frames& f,
                                                 const double* law, const double* __restrict x,
                                                 double* __restrict gx, double* __restrict gy,
                                                 double* __restrict gz, double* __restrict J_out) {
  const int *__restrict o0 = f.o0.data(), *__restrict o1 = f.o1.data(), *__restrict o2 = f.o2.data();
  const double *__restrict d00 = f.d00.data(), *__restrict d01 = f.d01.data();
  const double *__restrict d10 = f.d10.data(), *__restrict d11 = f.d11.data(), *__restrict A0 = f.A0.data();
  const std::size_t np = f.count;
#pragma omp simd
  for (std::size_t e = begin; e < end; ++e) {
    // Indexed loads x[offset + k] (offset = 3 node): what a gather instruction takes.
    const int i0 = o0[e], i1 = o1[e], i2 = o2[e];
    const double ax = x[i1] - x[i0], ay = x[i1 + 1] - x[i0 + 1], az = x[i1 + 2] - x[i0 + 2];  // edge 0 -> 1
    const double bx = x[i2] - x[i0], by = x[i2 + 1] - x[i0 + 1], bz = x[i2 + 2] - x[i0 + 2];  // edge 0 -> 2
    // F = Ds Dm^-1, by column.
    const double f0x = ax * d00[e] + bx * d10[e], f0y = ay * d00[e] + by * d10[e], f0z = az * d00[e] + bz * d10[e];
    const double f1x = ax * d01[e] + bx * d11[e], f1y = ay * d01[e] + by * d11[e], f1z = az * d01[e] + bz * d11[e];
    const double C00 = f0x * f0x + f0y * f0y + f0z * f0z;
    const double C01 = f0x * f1x + f0y * f1y + f0z * f1z;
    const double C11 = f1x * f1x + f1y * f1y + f1z * f1z;
    const double I = C00 + C11;
    const double J = std::sqrt(std::abs(C00 * C11 - C01 * C01));  // as in strain_of
    const FirstDerivatives w = first_derivatives<L>(law, I, J);
    const double a = 2.0 * w.W_I, c = w.W_J / J;
    const double q00 = a + c * C11, q01 = -c * C01, q11 = a + c * C00;
    const double m00 = A0[e] * (q00 * d00[e] + q01 * d01[e]), m01 = A0[e] * (q00 * d10[e] + q01 * d11[e]);
    const double m10 = A0[e] * (q01 * d00[e] + q11 * d01[e]), m11 = A0[e] * (q01 * d10[e] + q11 * d11[e]);
    const double r1x = f0x * m00 + f1x * m10, r1y = f0y * m00 + f1y * m10, r1z = f0z * m00 + f1z * m10;
    const double r2x = f0x * m01 + f1x * m11, r2y = f0y * m01 + f1y * m11, r2z = f0z * m01 + f1z * m11;
    gx[e] = -(r1x + r2x), gy[e] = -(r1y + r2y), gz[e] = -(r1z + r2z);
    gx[np + e] = r1x, gy[np + e] = r1y, gz[np + e] = r1z;
    gx[2 * np + e] = r2x, gy[2 * np + e] = r2y, gz[2 * np + e] = r2z;
    J_out[e] = J;
  }
}

}  // namespace

Eigen::Matrix2d ElasticFem::Frames::dm_inv(std::size_t e) const {
  Eigen::Matrix2d m;
  m << d00[e], d01[e], d10[e], d11[e];
  return m;
}

void ElasticFem::store_rows(std::size_t e, const Mat32& dE_dDs) {
  const std::size_t np = frames_.count;
  for (int k = 0; k < 3; ++k) {
    double* g = k == 0 ? grad_x_.data() : k == 1 ? grad_y_.data() : grad_z_.data();
    g[np + e] = dE_dDs(k, 0);
    g[2 * np + e] = dE_dDs(k, 1);
    g[e] = -(dE_dDs(k, 0) + dE_dDs(k, 1));
  }
}

ElasticFem::ElasticFem(const TriMesh& ref, const StrainEnergy& law, int threads, std::size_t first_node)
    : law_(law), threads_(threads), first_(first_node) {
  const std::size_t ne = ref.tris.size();
  const std::size_t np = (ne + kLanes - 1) / kLanes * kLanes;
  tris_.resize(ne);
  A0_.resize(ne);
  Frames& f = frames_;
  f.count = np;
  for (auto* v : {&f.o0, &f.o1, &f.o2}) v->resize(np);
  for (auto* v : {&f.d00, &f.d01, &f.d10, &f.d11, &f.A0}) v->assign(np, 0.0);
  for (auto* g : {&grad_x_, &grad_y_, &grad_z_}) g->assign(3 * np, 0.0);
  J_.assign(np, 1.0);
  std::vector<std::vector<int>> slots(ref.nodes.size());
  for (std::size_t e = 0; e < ne; ++e) {
    const Triangle& t = ref.tris[e];
    const Vec3 e1 = ref.nodes[t[1]] - ref.nodes[t[0]];
    const Vec3 e2 = ref.nodes[t[2]] - ref.nodes[t[0]];
    const Vec3 n = e1.cross(e2);
    if (!(n.norm() > 0)) throw std::invalid_argument("degenerate reference element");
    const Vec3 a = e1.normalized();
    const Vec3 b = n.normalized().cross(a);
    Eigen::Matrix2d Dm;
    Dm << e1.dot(a), e2.dot(a), e1.dot(b), e2.dot(b);
    const Eigen::Matrix2d Dm_inv = Dm.inverse();
    A0_[e] = 0.5 * std::abs(Dm.determinant());
    total_A0_ += A0_[e];
    for (int v = 0; v < 3; ++v) {
      slots[t[v]].push_back(int(v * np + e));
      tris_[e][v] = int(first_ + t[v]);
    }
    f.o0[e] = 3 * tris_[e][0], f.o1[e] = 3 * tris_[e][1], f.o2[e] = 3 * tris_[e][2];
    f.d00[e] = Dm_inv(0, 0), f.d01[e] = Dm_inv(0, 1), f.d10[e] = Dm_inv(1, 0), f.d11[e] = Dm_inv(1, 1);
    f.A0[e] = A0_[e];
  }
  // The padding repeats the last element's nodes and frame with zero area: finite, and zero rows.
  for (std::size_t e = ne; e < np && ne > 0; ++e) {
    f.o0[e] = f.o0[ne - 1], f.o1[e] = f.o1[ne - 1], f.o2[e] = f.o2[ne - 1];
    f.d00[e] = f.d00[ne - 1], f.d01[e] = f.d01[ne - 1], f.d10[e] = f.d10[ne - 1], f.d11[e] = f.d11[ne - 1];
  }
  node_start_.assign(1, 0);
  for (const auto& s : slots) {
    node_slot_.insert(node_slot_.end(), s.begin(), s.end());
    node_start_.push_back(int(node_slot_.size()));
  }
}

void ElasticFem::add_forces(const Positions& x, std::vector<Vec3>& force) {
  const std::size_t vectors = frames_.count / kLanes;
  // One contiguous range of whole vectors per thread, as a static schedule would give.
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    element_gradients(kLanes * (vectors * me / threads), kLanes * (vectors * (me + 1) / threads), x);
  }
  gather(force);
}

void ElasticFem::element_gradients(std::size_t begin, std::size_t end, const Positions& x) {
  const Frames& f = frames_;
  const double* xs = x.front().data();  // Vec3 is three packed doubles
  const double* p = law_.parameters();
  double *gx = grad_x_.data(), *gy = grad_y_.data(), *gz = grad_z_.data(), *J = J_.data();
  // An explicit switch, not law_.visit() with a lambda: the loop must be inlined into this
  // (cloned) function to get its instruction set.
  switch (law_.law()) {
    case LawType::neo_hookean: gradient_rows<LawType::neo_hookean>(begin, end, f, p, xs, gx, gy, gz, J); break;
    case LawType::evans_skalak: gradient_rows<LawType::evans_skalak>(begin, end, f, p, xs, gx, gy, gz, J); break;
    case LawType::skalak: gradient_rows<LawType::skalak>(begin, end, f, p, xs, gx, gy, gz, J); break;
    case LawType::quadratic: gradient_rows<LawType::quadratic>(begin, end, f, p, xs, gx, gy, gz, J); break;
  }
}

ElasticFem::ElementLinearisation ElasticFem::linearise(const Positions& x, std::size_t e) const {
  const ElementStrain s = strain_of(x, tris_[e], frames_.dm_inv(e));
  const EnergyDensity w = law_.evaluate(s.I, s.J);
  ElementLinearisation L;
  L.F = s.F;
  L.adjC = adjugate(s.C);
  L.FadjC = s.F * L.adjC;
  L.invJ = 1 / s.J;
  L.W_I = w.W_I;
  L.W_II = w.W_II;
  L.W_IJ = w.W_IJ;
  L.W_JJ = w.W_JJ;
  L.c = w.W_J / s.J;
  return L;
}

namespace {

// The derivative of an element's energy gradient rows along the edge-matrix change dDs (the
// directional derivative of P = 2 W_I F + c F adj(C), c = W_J / J, then A0 dP Dm^-T).
Mat32 gradient_derivative(const ElasticFem::ElementLinearisation& L, const Eigen::Matrix2d& Dm_inv, double A0,
                          const Mat32& dDs) {
  const Mat32 dF = dDs * Dm_inv;
  const Eigen::Matrix2d dC = dF.transpose() * L.F + L.F.transpose() * dF;
  const double dI = 2.0 * (L.F.array() * dF.array()).sum();
  const double dJ = (L.FadjC.array() * dF.array()).sum() * L.invJ;  // dJ/dF = F adj(C) / J
  const double dW_I = L.W_II * dI + L.W_IJ * dJ;
  const double dW_J = L.W_IJ * dI + L.W_JJ * dJ;
  const double dc = (dW_J - L.c * dJ) * L.invJ;
  const Mat32 dP = 2.0 * dW_I * L.F + 2.0 * L.W_I * dF + dc * L.FadjC + L.c * (dF * L.adjC + L.F * adjugate(dC));
  return A0 * dP * Dm_inv.transpose();
}

}  // namespace

void ElasticFem::add_hessian_entries(const Positions& x, double scale, std::vector<Eigen::Triplet<double>>& entries) const {
  entries.reserve(entries.size() + 81 * tris_.size());
  for (std::size_t e = 0; e < tris_.size(); ++e) {
    const Triangle& t = tris_[e];
    const ElementLinearisation L = linearise(x, e);
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) {
        // A unit move of vertex v along axis c changes the edge matrix Ds = [x1 - x0, x2 - x0].
        Mat32 dDs = Mat32::Zero();
        const double d0 = v == 1 ? 1.0 : v == 0 ? -1.0 : 0.0, d1 = v == 2 ? 1.0 : v == 0 ? -1.0 : 0.0;
        dDs(c, 0) = d0;
        dDs(c, 1) = d1;
        std::array<Vec3, 3> rows;
        const Mat32 d = gradient_derivative(L, frames_.dm_inv(e), A0_[e], dDs);
        rows[1] = d.col(0);
        rows[2] = d.col(1);
        rows[0] = -(rows[1] + rows[2]);
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k)
            entries.emplace_back(3 * t[r] + k, 3 * t[v] + c, scale * rows[r][k]);
      }
  }
}

void ElasticFem::add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) {
  const std::size_t ne = tris_.size(), nn = node_count();
  // A Krylov solve (or the power iteration) asks for many products at one x: the strain and the
  // law's derivatives there are kept, with a copy of this capsule's nodes to tell when x moved.
  const bool fresh = linearised_at_.same(x, first_, nn);
  if (!fresh) {
    linearised_at_.remember(x, first_, nn);
    lin_.resize(ne);
  }
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    element_gradient_derivatives(ne * me / threads, ne * (me + 1) / threads, x, v, !fresh);
  }
  gather(out);
}

void ElasticFem::element_gradient_derivatives(std::size_t begin, std::size_t end, const Positions& x,
                                              const std::vector<Vec3>& v, bool relinearise) {
  for (std::size_t e = begin; e < end; ++e) {
    if (relinearise) lin_[e] = linearise(x, e);
    const Triangle& t = tris_[e];
    Mat32 dDs;
    dDs.col(0) = v[t[1]] - v[t[0]];
    dDs.col(1) = v[t[2]] - v[t[0]];
    store_rows(e, gradient_derivative(lin_[e], frames_.dm_inv(e), A0_[e], dDs));
  }
}

void ElasticFem::gather(std::vector<Vec3>& out) const {
  const std::size_t nn = node_count();
  const double *gx = grad_x_.data(), *gy = grad_y_.data(), *gz = grad_z_.data();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t n = 0; n < nn; ++n) {
    double sx = 0, sy = 0, sz = 0;
    for (int k = node_start_[n]; k < node_start_[n + 1]; ++k) {
      const int r = node_slot_[k];
      sx += gx[r], sy += gy[r], sz += gz[r];
    }
    out[first_ + n] -= Vec3(sx, sy, sz);  // the force is minus the energy gradient
  }
}

double ElasticFem::energy(const Positions& x) const {
  double E = 0;
  for (std::size_t e = 0; e < tris_.size(); ++e) {
    const ElementStrain s = strain_of(x, tris_[e], frames_.dm_inv(e));
    E += A0_[e] * law_.evaluate(s.I, s.J).W;
  }
  return E;
}

}  // namespace ghostflow::sim
