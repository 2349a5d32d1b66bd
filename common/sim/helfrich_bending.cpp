#include "helfrich_bending.hpp"

#include <omp.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace ghostflow::sim {

BendingModulus bending_in_flow_units(const MembraneSpec& m) {
  // kb = kappa / (M a^2) and M = 1/G in units of eta*gamma_dot*a (strain_energy.hpp), so kappa =
  // kb / G in units of eta*gamma_dot*a^3; c0 is already in units of 1/a.
  return {m.bending.modulus / m.G, m.bending.spontaneous_curvature};
}

namespace {

// cot of the angle at x_m between the edges to x_j and x_k, and its gradient with respect to the
// three points (u = x_j - x_m, w = x_k - x_m, cot = u.w / |u x w|). |u x w| is twice the
// triangle's area whichever corner m is: the caller passes its inverse, shared by the three.
struct Cot {
  double value;
  Vec3 d_m, d_j, d_k;
};

[[gnu::always_inline]] inline Cot cot_with_gradient(const Vec3& xm, const Vec3& xj, const Vec3& xk, double inv_S) {
  const Vec3 u = xj - xm, w = xk - xm;
  const double C = u.dot(w), uu = u.squaredNorm(), ww = w.squaredNorm();
  const double C_S3 = C * inv_S * inv_S * inv_S;
  Cot c;
  c.value = C * inv_S;
  c.d_j = inv_S * w - C_S3 * (u * ww - C * w);
  c.d_k = inv_S * u - C_S3 * (w * uu - C * u);
  c.d_m = -(c.d_j + c.d_k);
  return c;
}

}  // namespace

HelfrichBending::HelfrichBending(const TriMesh& ref, const BendingModulus& modulus, int threads, std::size_t first_node)
    : modulus_(modulus), threads_(threads), first_(first_node), nodes_(ref.nodes.size()) {
  tris_.resize(ref.tris.size());
  std::vector<std::vector<int>> slots(nodes_);
  // A closed, consistently oriented surface has every directed edge once and its reverse once.
  std::set<std::pair<int, int>> directed;
  for (std::size_t t = 0; t < ref.tris.size(); ++t) {
    const Triangle& tri = ref.tris[t];
    for (int v = 0; v < 3; ++v) {
      tris_[t][v] = int(first_ + tri[v]);
      slots[tri[v]].push_back(int(3 * t + v));
      if (!directed.emplace(tri[v], tri[(v + 1) % 3]).second)
        throw std::invalid_argument("bending: an edge appears twice in the same direction (mesh not consistently oriented)");
    }
  }
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a})) throw std::invalid_argument("bending: the mesh is not closed (an edge has one triangle)");
  slot_start_.assign(1, 0);
  for (const auto& node : slots) {
    slot_.insert(slot_.end(), node.begin(), node.end());
    slot_start_.push_back(int(slot_.size()));
  }
  tri_grad_.resize(tris_.size());
}

void HelfrichBending::measure_triangles(std::size_t begin, std::size_t end, const Positions& x, Geometry& g) const {
  for (std::size_t t = begin; t < end; ++t) {
    const Vec3 &a = x[tris_[t][0]], &b = x[tris_[t][1]], &c = x[tris_[t][2]];
    const Vec3 n = (b - a).cross(c - a);
    g.normal[t] = n;
    const double n_norm = n.norm(), inv_n = 1.0 / n_norm;  // |u x w| at every corner
    auto& cot = g.cot[t];
    cot = {(b - a).dot(c - a) * inv_n, (c - b).dot(a - b) * inv_n, (a - c).dot(b - c) * inv_n};
    signed char obtuse = -1;
    for (int v = 0; v < 3; ++v)
      if (cot[v] < 0) obtuse = static_cast<signed char>(v);
    g.obtuse[t] = obtuse;
    // L_a = (cot_c (x_a - x_b) + cot_b (x_a - x_c)) / 2, cyclic.
    g.L_part[t] = {0.5 * (cot[2] * (a - b) + cot[1] * (a - c)), 0.5 * (cot[0] * (b - c) + cot[2] * (b - a)),
                   0.5 * (cot[1] * (c - a) + cot[0] * (c - b))};
    const double At = 0.5 * n_norm;
    if (obtuse < 0) {
      // Voronoi cell: corner v gets (|e_vj|^2 cot_k + |e_vk|^2 cot_j) / 8.
      const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
      g.area_part[t] = {(ab * cot[2] + ca * cot[1]) / 8, (bc * cot[0] + ab * cot[2]) / 8,
                        (ca * cot[1] + bc * cot[0]) / 8};
    } else {
      for (int v = 0; v < 3; ++v) g.area_part[t][v] = v == obtuse ? At / 2 : At / 4;
    }
  }
}

void HelfrichBending::measure(const Positions& x, Geometry& g) const {
  const std::size_t nt = tris_.size();
  g.cot.resize(nt);
  g.area_part.resize(nt);
  g.L_part.resize(nt);
  g.normal.resize(nt);
  g.obtuse.resize(nt);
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
      for (int k = slot_start_[n]; k < slot_start_[n + 1]; ++k) {
        const int t = slot_[k] / 3, v = slot_[k] % 3;
        L += g.L_part[t][v];
        N += g.normal[t];
        A += g.area_part[t][v];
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
  const auto &p = p_, &q = q_;
  const auto& c = c_;
  for (std::size_t t = begin; t < end; ++t) {
    const Triangle& tri = tris_[t];
    const Vec3 X[3] = {x[tri[0]], x[tri[1]], x[tri[2]]};
    const int local[3] = {int(tri[0] - first_), int(tri[1] - first_), int(tri[2] - first_)};
    std::array<Vec3, 3> grad = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    const bool voronoi = g.obtuse[t] < 0;
    const double inv_S = 1.0 / g.normal[t].norm();
    // The angle at corner m is opposite the edge (j, k): its cot weighs
    //   (1/2) (p_j - p_k) . (x_j - x_k)          from L_j and L_k
    //   (1/8) |x_j - x_k|^2 (c_j + c_k)          from the Voronoi areas of j and k
    for (int m = 0; m < 3; ++m) {
      const int j = (m + 1) % 3, k = (m + 2) % 3;
      const Vec3 e = X[j] - X[k];
      const Vec3 dp = p[local[j]] - p[local[k]];
      const double cjk = c[local[j]] + c[local[k]];
      double weight = 0.5 * dp.dot(e);
      if (voronoi) weight += 0.125 * e.squaredNorm() * cjk;
      const Cot ct = cot_with_gradient(X[m], X[j], X[k], inv_S);
      grad[m] += weight * ct.d_m;
      grad[j] += weight * ct.d_j;
      grad[k] += weight * ct.d_k;
      // The explicit edge vectors in L and in the Voronoi areas.
      Vec3 direct = 0.5 * ct.value * dp;
      if (voronoi) direct += 0.25 * ct.value * cjk * e;
      grad[j] += direct;
      grad[k] -= direct;
    }
    // Normals: N_i holds n_t for each corner i, so Q = q_a + q_b + q_c meets d n_t, with
    // d(Q . n_t)/dx_a = (x_b - x_c) x Q, cyclic.
    const Vec3 Q = q[local[0]] + q[local[1]] + q[local[2]];
    for (int v = 0; v < 3; ++v) grad[v] += (X[(v + 1) % 3] - X[(v + 2) % 3]).cross(Q);
    // An obtuse triangle gives fixed fractions of its area A_t; dA_t/dx_a = nhat x (x_c - x_b) / 2.
    if (!voronoi) {
      const int o = g.obtuse[t];
      double share = 0;
      for (int v = 0; v < 3; ++v) share += c[local[v]] * (v == o ? 0.5 : 0.25);
      const Vec3 nhat = inv_S * g.normal[t];
      for (int v = 0; v < 3; ++v) grad[v] += share * 0.5 * nhat.cross(X[(v + 2) % 3] - X[(v + 1) % 3]);
    }
    tri_grad_[t] = grad;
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
      Vec3 grad = Vec3::Zero();
      const Vec3* rows = tri_grad_.front().data();  // 3 rows per triangle, contiguous
      for (int k = slot_start_[n]; k < slot_start_[n + 1]; ++k) grad += rows[slot_[k]];
      force[first_ + n] -= grad;
    }
  }
}

}  // namespace ghostflow::sim
