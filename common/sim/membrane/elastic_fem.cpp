#include "sim/membrane/elastic_fem.hpp"

#include "sim/lane_triple.hpp"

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
  // A switch with the loop written out in each case: it must be inlined into this (cloned)
  // function to get its instruction set.
  switch (law_.law()) {
    case LawType::neo_hookean: gradient_rows<LawType::neo_hookean>(begin, end, f, p, xs, gx, gy, gz, J); break;
    case LawType::evans_skalak: gradient_rows<LawType::evans_skalak>(begin, end, f, p, xs, gx, gy, gz, J); break;
    case LawType::skalak: gradient_rows<LawType::skalak>(begin, end, f, p, xs, gx, gy, gz, J); break;
    case LawType::quadratic: gradient_rows<LawType::quadratic>(begin, end, f, p, xs, gx, gy, gz, J); break;
  }
}

ElasticFem::ElementState ElasticFem::state_of(const Positions& x, std::size_t e) const {
  const ElementStrain s = strain_of(x, tris_[e], frames_.dm_inv(e));
  const EnergyDensity w = law_.evaluate(s.I, s.J);
  ElementState L;
  for (int k = 0; k < 3; ++k) L.f0[k] = s.F(k, 0), L.f1[k] = s.F(k, 1);
  L.C00 = s.C(0, 0), L.C01 = s.C(0, 1), L.C11 = s.C(1, 1);
  L.invJ = 1 / s.J;
  L.W_I = w.W_I;
  L.W_II = w.W_II;
  L.W_IJ = w.W_IJ;
  L.W_JJ = w.W_JJ;
  L.c = w.W_J / s.J;
  return L;
}

void ElasticFem::Linearisation::resize(std::size_t n) {
  for (auto* v : {&f0x, &f0y, &f0z, &f1x, &f1y, &f1z, &C00, &C01, &C11, &invJ, &W_I, &W_II, &W_IJ, &W_JJ, &c})
    v->resize(n);
}

void ElasticFem::Linearisation::set(std::size_t e, const ElementState& s) {
  f0x[e] = s.f0[0], f0y[e] = s.f0[1], f0z[e] = s.f0[2], f1x[e] = s.f1[0], f1y[e] = s.f1[1], f1z[e] = s.f1[2];
  C00[e] = s.C00, C01[e] = s.C01, C11[e] = s.C11, invJ[e] = s.invJ;
  W_I[e] = s.W_I, W_II[e] = s.W_II, W_IJ[e] = s.W_IJ, W_JJ[e] = s.W_JJ, c[e] = s.c;
}

namespace {

using namespace lanes;

// The derivative of an element's energy gradient columns g1, g2 (the rows of vertices 1 and 2)
// along the edge-matrix change dDs = [a, b]: the directional derivative of P = 2 W_I F + c F adj(C),
// c = W_J / J, then A0 dP Dm^-T, by column, so that the derivative loop vectorises across
// elements; the Hessian's entries use it too. F = [f0, f1], adj(C) = [[C11, -C01], [-C01, C00]].
[[gnu::always_inline]] inline void derivative_columns(const ElasticFem::ElementState& L, double d00, double d01,
                                                      double d10, double d11, double A0, D3 a, D3 b, D3& g1,
                                                      D3& g2) {
  const D3 f0{L.f0[0], L.f0[1], L.f0[2]}, f1{L.f1[0], L.f1[1], L.f1[2]};
  const D3 dF0 = d00 * a + d10 * b, dF1 = d01 * a + d11 * b;  // dF = dDs Dm^-1
  const D3 FadjC0 = L.C11 * f0 - L.C01 * f1, FadjC1 = L.C00 * f1 - L.C01 * f0;
  const double dI = 2.0 * (dot(f0, dF0) + dot(f1, dF1));
  const double dJ = (dot(FadjC0, dF0) + dot(FadjC1, dF1)) * L.invJ;  // dJ/dF = F adj(C) / J
  const double dC00 = 2.0 * dot(f0, dF0), dC01 = dot(dF0, f1) + dot(f0, dF1), dC11 = 2.0 * dot(f1, dF1);
  const double dW_I = L.W_II * dI + L.W_IJ * dJ;
  const double dW_J = L.W_IJ * dI + L.W_JJ * dJ;
  const double dc = (dW_J - L.c * dJ) * L.invJ;
  // dP = 2 dW_I F + 2 W_I dF + dc F adj(C) + c (dF adj(C) + F adj(dC)), by column.
  const D3 dP0 = (2.0 * dW_I) * f0 + (2.0 * L.W_I) * dF0 + dc * FadjC0 +
                 L.c * ((L.C11 * dF0 - L.C01 * dF1) + (dC11 * f0 - dC01 * f1));
  const D3 dP1 = (2.0 * dW_I) * f1 + (2.0 * L.W_I) * dF1 + dc * FadjC1 +
                 L.c * ((L.C00 * dF1 - L.C01 * dF0) + (dC00 * f1 - dC01 * f0));
  g1 = A0 * (d00 * dP0 + d01 * dP1);
  g2 = A0 * (d10 * dP0 + d11 * dP1);
}

}  // namespace

void ElasticFem::add_hessian_entries(const Positions& x, double scale, std::vector<Eigen::Triplet<double>>& entries) const {
  entries.reserve(entries.size() + 81 * tris_.size());
  const Frames& f = frames_;
  for (std::size_t e = 0; e < tris_.size(); ++e) {
    const Triangle& t = tris_[e];
    const ElementState L = state_of(x, e);
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) {
        // A unit move of vertex v along axis c changes the edge matrix Ds = [x1 - x0, x2 - x0].
        const double da = v == 1 ? 1.0 : v == 0 ? -1.0 : 0.0, db = v == 2 ? 1.0 : v == 0 ? -1.0 : 0.0;
        const D3 a{c == 0 ? da : 0.0, c == 1 ? da : 0.0, c == 2 ? da : 0.0};
        const D3 b{c == 0 ? db : 0.0, c == 1 ? db : 0.0, c == 2 ? db : 0.0};
        D3 rows[3];
        derivative_columns(L, f.d00[e], f.d01[e], f.d10[e], f.d11[e], f.A0[e], a, b, rows[1], rows[2]);
        rows[0] = -1.0 * (rows[1] + rows[2]);
        for (int r = 0; r < 3; ++r) {
          const double row[3] = {rows[r].x, rows[r].y, rows[r].z};
          for (int k = 0; k < 3; ++k) entries.emplace_back(3 * t[r] + k, 3 * t[v] + c, scale * row[k]);
        }
      }
  }
}

void ElasticFem::add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out) {
  const std::size_t ne = tris_.size(), np = frames_.count, nn = node_count();
  // A Krylov solve (or the power iteration) asks for many products at one x: the strain and the
  // law's derivatives there are kept, with a copy of this capsule's nodes to tell when x moved.
  const bool fresh = linearised_at_.same(x, first_, nn);
  if (!fresh) {
    linearised_at_.remember(x, first_, nn);
    lin_.resize(np);
  }
  const std::size_t vectors = np / kLanes;
#pragma omp parallel num_threads(threads_)
  {
    const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
    const std::size_t begin = kLanes * (vectors * me / threads), end = kLanes * (vectors * (me + 1) / threads);
    // The padding's states are those of the last element (its rows have zero area).
    if (!fresh)
      for (std::size_t e = begin; e < end; ++e) lin_.set(e, state_of(x, std::min(e, ne - 1)));
    element_gradient_derivatives(begin, end, v);
  }
  gather(out);
}

void ElasticFem::element_gradient_derivatives(std::size_t begin, std::size_t end, const std::vector<Vec3>& v) {
  const Frames& f = frames_;
  const double* __restrict vs = v.front().data();  // Vec3 is three packed doubles
  // Raw pointers: the loop's loads must be seen as plain strided arrays to vectorise.
  const double *__restrict f0x = lin_.f0x.data(), *__restrict f0y = lin_.f0y.data(), *__restrict f0z = lin_.f0z.data();
  const double *__restrict f1x = lin_.f1x.data(), *__restrict f1y = lin_.f1y.data(), *__restrict f1z = lin_.f1z.data();
  const double *__restrict C00 = lin_.C00.data(), *__restrict C01 = lin_.C01.data(), *__restrict C11 = lin_.C11.data();
  const double *__restrict invJ = lin_.invJ.data(), *__restrict W_I = lin_.W_I.data(), *__restrict W_II = lin_.W_II.data();
  const double *__restrict W_IJ = lin_.W_IJ.data(), *__restrict W_JJ = lin_.W_JJ.data(), *__restrict c = lin_.c.data();
  const double *__restrict d00 = f.d00.data(), *__restrict d01 = f.d01.data(), *__restrict d10 = f.d10.data();
  const double *__restrict d11 = f.d11.data(), *__restrict A0 = f.A0.data();
  const int *__restrict o0 = f.o0.data(), *__restrict o1 = f.o1.data(), *__restrict o2 = f.o2.data();
  double *__restrict gx = grad_x_.data(), *__restrict gy = grad_y_.data(), *__restrict gz = grad_z_.data();
  const std::size_t np = f.count;
  // `ivdep` (the elements' rows never overlap the inputs), not `omp simd`: that would give every
  // local aggregate (D3) a per-lane array in memory before inlining.
#pragma GCC ivdep
  for (std::size_t e = begin; e < end; ++e) {
    const ElementState s{{f0x[e], f0y[e], f0z[e]}, {f1x[e], f1y[e], f1z[e]}, C00[e], C01[e], C11[e], invJ[e],
                         W_I[e], W_II[e], W_IJ[e], W_JJ[e], c[e]};
    const int i0 = o0[e], i1 = o1[e], i2 = o2[e];
    const D3 v0{vs[i0], vs[i0 + 1], vs[i0 + 2]};
    const D3 a = D3{vs[i1], vs[i1 + 1], vs[i1 + 2]} - v0, b = D3{vs[i2], vs[i2 + 1], vs[i2 + 2]} - v0;
    D3 g1, g2;
    derivative_columns(s, d00[e], d01[e], d10[e], d11[e], A0[e], a, b, g1, g2);
    gx[e] = -(g1.x + g2.x), gy[e] = -(g1.y + g2.y), gz[e] = -(g1.z + g2.z);
    gx[np + e] = g1.x, gy[np + e] = g1.y, gz[np + e] = g1.z;
    gx[2 * np + e] = g2.x, gy[2 * np + e] = g2.y, gz[2 * np + e] = g2.z;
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
