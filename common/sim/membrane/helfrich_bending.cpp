#include "sim/membrane/helfrich_bending.hpp"

#include "sim/lane_triple.hpp"
#include "sim/membrane/mesh_topology.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {

BendingModulus bending_in_flow_units(const MembraneSpec& m) {
  // kb = kappa / (M a^2) and M = 1/G in units of eta*gamma_dot*a (strain_energy.hpp), so kappa =
  // kb / G in units of eta*gamma_dot*a^3; c0 is already in units of 1/a.
  return {m.bending.modulus / m.G, m.bending.spontaneous_curvature};
}

HelfrichBending::HelfrichBending(const TriMesh& ref, const BendingModulus& modulus, int threads, std::size_t first_node)
    : modulus_(modulus), threads_(threads), first_(first_node), nodes_(ref.nodes.size()) {
  tris_.resize(ref.tris.size());
  for (std::size_t t = 0; t < ref.tris.size(); ++t)
    for (int v = 0; v < 3; ++v) tris_[t][v] = int(first_ + ref.tris[t][v]);
  // A closed, consistently oriented surface has every directed edge once and its reverse once.
  const EdgeNeighbours edges = edge_neighbours(ref.tris);
  if (!edges.oriented)
    throw std::invalid_argument("bending: an edge appears twice in the same direction (mesh not consistently oriented)");
  if (!edges.closed) throw std::invalid_argument("bending: the mesh is not closed (an edge has one triangle)");
  CornerSlots corners = corner_slots(ref.tris, nodes_);
  slot_start_ = std::move(corners.start);
  slot_ = std::move(corners.slot);
  const std::size_t nt = tris_.size();
  corner_offset_.resize(3 * nt);
  corner_local_.resize(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int v = 0; v < 3; ++v) {
      corner_offset_[v * nt + t] = 3 * tris_[t][v];
      corner_local_[v * nt + t] = ref.tris[t][v];
    }
  for (auto* g : {&grad_x_, &grad_y_, &grad_z_}) g->assign(3 * nt, 0.0);
  grad_slot_.resize(slot_.size());
  for (std::size_t k = 0; k < slot_.size(); ++k) grad_slot_[k] = (slot_[k] % 3) * int(nt) + slot_[k] / 3;
}

namespace {

using namespace lanes;

// What the angle at corner m (opposite the edge (j, k)) adds to the three corners' gradients:
// its cot (u = x_j - x_m, w = x_k - x_m, cot = u.w / |u x w|, inv_S = 1 / |u x w|) weighs
//   (1/2) (p_j - p_k) . (x_j - x_k)          from L_j and L_k
//   (1/8) |x_j - x_k|^2 (c_j + c_k)          from the Voronoi areas of j and k (voronoi = 1)
// and the edge vectors in L and in the Voronoi areas add their explicit terms to j and k.
[[gnu::always_inline]] inline void corner_terms(D3 xm, D3 xj, D3 xk, D3 pj, D3 pk, double cjk, double voronoi,
                                                double inv_S, D3& gm, D3& gj, D3& gk) {
  const D3 e = xj - xk, dp = pj - pk;
  const double weight = 0.5 * dot(dp, e) + voronoi * (0.125 * dot(e, e) * cjk);
  const D3 u = xj - xm, w = xk - xm;
  const double C = dot(u, w), uu = dot(u, u), ww = dot(w, w);
  const double C_S3 = C * inv_S * inv_S * inv_S, cot = C * inv_S;
  const D3 d_j = inv_S * w - C_S3 * (ww * u - C * w);
  const D3 d_k = inv_S * u - C_S3 * (uu * w - C * u);
  gm = gm - weight * (d_j + d_k);
  gj = gj + weight * d_j;
  gk = gk + weight * d_k;
  const D3 direct = (0.5 * cot) * dp + voronoi * ((0.25 * cot * cjk) * e);
  gj = gj + direct;
  gk = gk - direct;
}

}  // namespace

void HelfrichBending::measure_triangles(std::size_t begin, std::size_t end, const Positions& x, Geometry& g) const {
  const std::size_t nt = tris_.size();
  const double* xs = x.front().data();  // Vec3 is three packed doubles
  const int *o0 = corner_offset_.data(), *o1 = o0 + nt, *o2 = o1 + nt;
  double* normal = g.normal.front().data();
  double* L_part = g.L_part.front().front().data();  // 3 corners x 3 components per triangle
  double* area_part = g.area_part.front().data();
  double* share = g.corner_share.front().data();
  double* voronoi = g.voronoi.data();
  // Branch-free (which corner is obtuse, if any, selects by flags), so that it vectorises;
  // `ivdep`: a triangle's outputs never overlap the positions.
#pragma GCC ivdep
  for (std::size_t t = begin; t < end; ++t) {
    const D3 a = load3(xs, o0[t]), b = load3(xs, o1[t]), c = load3(xs, o2[t]);
    const D3 n = cross(b - a, c - a);
    const double n_norm = std::sqrt(dot(n, n)), inv_n = 1.0 / n_norm;  // |u x w| at every corner
    const double cot0 = dot(b - a, c - a) * inv_n, cot1 = dot(c - b, a - b) * inv_n, cot2 = dot(a - c, b - c) * inv_n;
    // At most one angle of a triangle is obtuse (cot < 0).
    const double ob0 = cot0 < 0 ? 1.0 : 0.0, ob1 = cot1 < 0 ? 1.0 : 0.0, ob2 = cot2 < 0 ? 1.0 : 0.0;
    const double vor = 1.0 - (ob0 + ob1 + ob2);
    // L_a = (cot_c (x_a - x_b) + cot_b (x_a - x_c)) / 2, cyclic.
    const D3 La = 0.5 * (cot2 * (a - b) + cot1 * (a - c));
    const D3 Lb = 0.5 * (cot0 * (b - c) + cot2 * (b - a));
    const D3 Lc = 0.5 * (cot1 * (c - a) + cot0 * (c - b));
    // Voronoi cell: corner v gets (|e_vj|^2 cot_k + |e_vk|^2 cot_j) / 8; an obtuse triangle A_t/2
    // at the obtuse corner and A_t/4 at the others.
    const double ab = dot(b - a, b - a), bc = dot(c - b, c - b), ca = dot(a - c, a - c);
    const double At = 0.5 * n_norm;
    const double s0 = (1.0 - vor) * (0.25 + 0.25 * ob0), s1 = (1.0 - vor) * (0.25 + 0.25 * ob1),
                 s2 = (1.0 - vor) * (0.25 + 0.25 * ob2);
    const double area0 = vor * ((ab * cot2 + ca * cot1) / 8) + s0 * At;
    const double area1 = vor * ((bc * cot0 + ab * cot2) / 8) + s1 * At;
    const double area2 = vor * ((ca * cot1 + bc * cot0) / 8) + s2 * At;
    normal[3 * t] = n.x, normal[3 * t + 1] = n.y, normal[3 * t + 2] = n.z;
    double* L = L_part + 9 * t;
    L[0] = La.x, L[1] = La.y, L[2] = La.z, L[3] = Lb.x, L[4] = Lb.y, L[5] = Lb.z, L[6] = Lc.x, L[7] = Lc.y, L[8] = Lc.z;
    area_part[3 * t] = area0, area_part[3 * t + 1] = area1, area_part[3 * t + 2] = area2;
    share[3 * t] = s0, share[3 * t + 1] = s1, share[3 * t + 2] = s2;
    voronoi[t] = vor;
  }
}

void HelfrichBending::measure(const Positions& x, Geometry& g) const {
  const std::size_t nt = tris_.size();
  g.area_part.resize(nt);
  g.L_part.resize(nt);
  g.normal.resize(nt);
  g.voronoi.resize(nt);
  g.corner_share.resize(nt);
  g.L.resize(nodes_);
  g.nu.resize(nodes_);
  g.area.resize(nodes_);
  g.normal_norm.resize(nodes_);
  g.twoH.resize(nodes_);
#pragma omp parallel num_threads(threads_)
  {
    {
      const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
      measure_triangles(nt * me / threads, nt * (me + 1) / threads, x, g);
    }
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t n = 0; n < nodes_; ++n) {
      Vec3 L = Vec3::Zero(), N = Vec3::Zero();
      double A = 0;
      const Vec3* L_part = g.L_part.front().data();     // corner slot 3 t + v
      const double* area_part = g.area_part.front().data();
      for (int k = slot_start_[n]; k < slot_start_[n + 1]; ++k) {
        const int slot = slot_[k];
        L += L_part[slot];
        N += g.normal[slot / 3];
        A += area_part[slot];
      }
      g.L[n] = L;
      g.area[n] = A;
      g.normal_norm[n] = N.norm();
      g.nu[n] = N / g.normal_norm[n];
      g.twoH[n] = L.dot(g.nu[n]) / A;
    }
  }
}

double HelfrichBending::energy(const Positions& x) const {
  Geometry& g = geom_;
  measure(x, g);
  double E = 0;
  for (std::size_t n = 0; n < nodes_; ++n) {
    const double gi = g.twoH[n] - modulus_.c0;
    E += 0.5 * modulus_.kappa * g.area[n] * gi * gi;
  }
  return E;
}

std::vector<double> HelfrichBending::mean_curvature_2H(const Positions& x) const {
  measure(x, geom_);
  return geom_.twoH;
}


void HelfrichBending::triangle_gradients(std::size_t begin, std::size_t end, const Positions& x, const Geometry& g) {
  const std::size_t nt = tris_.size();
  const double* xs = x.front().data();  // Vec3 is three packed doubles
  const double *ps = p_.front().data(), *qs = q_.front().data(), *cs = c_.data();
  const double* ns = g.normal.front().data();
  const double* share = g.corner_share.front().data();
  const double* voronoi = g.voronoi.data();
  const int *o0 = corner_offset_.data(), *o1 = o0 + nt, *o2 = o1 + nt;
  const int *l0 = corner_local_.data(), *l1 = l0 + nt, *l2 = l1 + nt;
  double *gx = grad_x_.data(), *gy = grad_y_.data(), *gz = grad_z_.data();
  // Branch-free (an obtuse triangle's terms are weighed by its flags), so that it vectorises;
  // `ivdep`: a triangle's rows never overlap its inputs.
#pragma GCC ivdep
  for (std::size_t t = begin; t < end; ++t) {
    const D3 X0 = load3(xs, o0[t]), X1 = load3(xs, o1[t]), X2 = load3(xs, o2[t]);
    const int a = l0[t], b = l1[t], c = l2[t];
    const D3 p0 = load3(ps, 3 * a), p1 = load3(ps, 3 * b), p2 = load3(ps, 3 * c);
    const double c0 = cs[a], c1 = cs[b], c2 = cs[c], vor = voronoi[t];
    const D3 n = load3(ns, 3 * int(t));
    const double inv_S = 1.0 / std::sqrt(dot(n, n));
    D3 g0{0, 0, 0}, g1{0, 0, 0}, g2{0, 0, 0};
    corner_terms(X0, X1, X2, p1, p2, c1 + c2, vor, inv_S, g0, g1, g2);
    corner_terms(X1, X2, X0, p2, p0, c2 + c0, vor, inv_S, g1, g2, g0);
    corner_terms(X2, X0, X1, p0, p1, c0 + c1, vor, inv_S, g2, g0, g1);
    // Normals: N_i holds n_t for each corner i, so Q = q_a + q_b + q_c meets d n_t, with
    // d(Q . n_t)/dx_a = (x_b - x_c) x Q, cyclic.
    const D3 Q = load3(qs, 3 * a) + load3(qs, 3 * b) + load3(qs, 3 * c);
    g0 = g0 + cross(X1 - X2, Q);
    g1 = g1 + cross(X2 - X0, Q);
    g2 = g2 + cross(X0 - X1, Q);
    // An obtuse triangle gives fixed fractions of its area A_t (corner_share, 0 for the others);
    // dA_t/dx_a = nhat x (x_c - x_b) / 2.
    const double half_share = (c0 * share[3 * t] + c1 * share[3 * t + 1] + c2 * share[3 * t + 2]) * 0.5;
    const D3 nhat = inv_S * n;
    g0 = g0 + half_share * cross(nhat, X2 - X1);
    g1 = g1 + half_share * cross(nhat, X0 - X2);
    g2 = g2 + half_share * cross(nhat, X1 - X0);
    gx[t] = g0.x, gy[t] = g0.y, gz[t] = g0.z;
    gx[nt + t] = g1.x, gy[nt + t] = g1.y, gz[nt + t] = g1.z;
    gx[2 * nt + t] = g2.x, gy[2 * nt + t] = g2.y, gz[2 * nt + t] = g2.z;
  }
}

void HelfrichBending::add_forces(const Positions& x, std::vector<Vec3>& force) {
  Geometry& g = geom_;
  measure(x, g);
  const double kappa = modulus_.kappa, c0 = modulus_.c0;
  // E = sum_i (kappa/2) A_i g_i^2, g_i = 2H_i - c0, 2H_i = L_i . nu_i / A_i, nu_i = N_i / |N_i|:
  //   dE_i = p_i . dL_i + q_i . dN_i + c_i dA_i   with
  //   p_i = kappa g_i nu_i,  q_i = kappa g_i (L_i - (L_i . nu_i) nu_i) / |N_i|,
  //   c_i = kappa g_i^2 / 2 - kappa g_i 2H_i.
  // L_i, N_i and A_i are sums of per-triangle parts, so the gradient is assembled triangle by
  // triangle and gathered per node.
  p_.resize(nodes_);
  q_.resize(nodes_);
  c_.resize(nodes_);
  auto& p = p_;
  auto& q = q_;
  auto& c = c_;
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static)
    for (std::size_t n = 0; n < nodes_; ++n) {
      const double gi = g.twoH[n] - c0;
      p[n] = kappa * gi * g.nu[n];
      q[n] = kappa * gi * (g.L[n] - g.L[n].dot(g.nu[n]) * g.nu[n]) / g.normal_norm[n];
      c[n] = 0.5 * kappa * gi * gi - kappa * gi * g.twoH[n];
    }
    {
      const std::size_t nt = tris_.size();
      const std::size_t threads = std::size_t(omp_get_num_threads()), me = std::size_t(omp_get_thread_num());
      triangle_gradients(nt * me / threads, nt * (me + 1) / threads, x, g);
    }
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t n = 0; n < nodes_; ++n) {
      double sx = 0, sy = 0, sz = 0;
      for (int k = slot_start_[n]; k < slot_start_[n + 1]; ++k) {
        const int r = grad_slot_[k];
        sx += grad_x_[r], sy += grad_y_[r], sz += grad_z_[r];
      }
      force[first_ + n] -= Vec3(sx, sy, sz);
    }
  }
}

}  // namespace ghostflow::sim
