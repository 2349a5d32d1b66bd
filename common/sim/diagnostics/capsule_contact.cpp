#include "sim/diagnostics/capsule_contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ghostflow::sim {

namespace {

// A node that has crossed another membrane by less than this, in units of h, is not counted
// as inside: membranes grazing each other at the mesh's scale, well within the kernel's reach,
// are the capsules_in_contact warning's business, not a failure.
constexpr double inside_tolerance_h = 0.1;

struct Sphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0;
};

Sphere bounding_sphere(const Positions& x, const CapsuleNodes& c) {
  Sphere s;
  for (std::size_t i = c.first; i < c.first + c.count; ++i) s.centre += x[i];
  s.centre /= double(std::max<std::size_t>(1, c.count));
  for (std::size_t i = c.first; i < c.first + c.count; ++i) s.radius = std::max(s.radius, (x[i] - s.centre).norm());
  return s;
}

// The periodic image of `b` nearest to `a`: the shift to subtract from b's positions.
Vec3 nearest_image_shift(const Vec3& a, const Vec3& b, double box) {
  const Vec3 d = b - a;
  return Vec3(box * std::round(d.x() / box), box * std::round(d.y() / box), box * std::round(d.z() / box));
}

// The nearest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5),
// and which feature it lies on: -1 the face, 0..2 the vertex a, b or c, 3..5 the edge ab, bc
// or ca.
struct NearestOnTriangle {
  Vec3 point = Vec3::Zero();
  int feature = -1;
};

NearestOnTriangle nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + (d1 / (d1 - d3)) * ab, 3};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + (d2 / (d2 - d6)) * ac, 5};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), 4};
  const double denom = 1 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), -1};
}

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

// The angle-weighted pseudo-normal of the host's feature the nearest point lies on (Baerentzen &
// Aanaes): a face's normal, the sum of an edge's two faces' normals, or the sum over a vertex's
// faces of their normals times the face's angle at the vertex.
Vec3 pseudo_normal(const Positions& x, const CapsuleNodes& host, const SurfaceTopology& topo, int t, int feature) {
  const auto& tris = *host.tris;
  const auto normal_of = [&](int f) {
    const Triangle& tri = tris[std::size_t(f)];
    return unit_normal(x[tri[0]], x[tri[1]], x[tri[2]]);
  };
  if (feature < 0) return normal_of(t);
  if (feature >= 3) return normal_of(t) + normal_of(topo.across[3 * std::size_t(t) + std::size_t(feature - 3)]);
  const int v = tris[std::size_t(t)][feature];
  const std::size_t local = std::size_t(v) - host.first;
  Vec3 sum = Vec3::Zero();
  for (int k = topo.corners.begin(local); k < topo.corners.end(local); ++k) {
    const int slot = topo.corners.slot[std::size_t(k)];
    const Triangle& f = tris[std::size_t(slot / 3)];
    const int at = slot % 3;
    const Vec3 e1 = x[f[(at + 1) % 3]] - x[v], e2 = x[f[(at + 2) % 3]] - x[v];
    sum += std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * unit_normal(x[f[0]], x[f[1]], x[f[2]]);
  }
  return sum;
}

// The triangles of `host` (shifted by -shift) near the guest's sphere, binned by cells of side at
// least h: each in every cell its bounding box overlaps, so that every triangle within h of a
// point is in one of the 27 cells around it, however stretched (a membrane's elements may outgrow
// h). The cells are a dense block over the triangles' extent (at most 32 a side, wider cells on
// fine grids), so that a lookup is an index.
class TriangleCells {
 public:
  TriangleCells(const Positions& x, const CapsuleNodes& host, const Vec3& shift, const Sphere& near, double h) {
    const auto& tris = *host.tris;
    std::vector<std::pair<Vec3, Vec3>> boxes;
    std::vector<int> kept;
    Vec3 lo_all = Vec3::Constant(std::numeric_limits<double>::infinity()), hi_all = -lo_all;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      Vec3 lo = x[tris[t][0]] - shift, hi = lo;
      for (int k = 1; k < 3; ++k) {
        lo = lo.cwiseMin(x[tris[t][k]] - shift);
        hi = hi.cwiseMax(x[tris[t][k]] - shift);
      }
      // The box's distance from the guest's centre: farther than its radius + h, never needed.
      const Vec3 nearest = near.centre.cwiseMax(lo).cwiseMin(hi);
      if ((nearest - near.centre).norm() > near.radius + h) continue;
      boxes.emplace_back(lo, hi);
      kept.push_back(int(t));
      lo_all = lo_all.cwiseMin(lo);
      hi_all = hi_all.cwiseMax(hi);
    }
    if (kept.empty()) return;
    cell_ = std::max(h, (hi_all - lo_all).maxCoeff() / double(max_cells_a_side - 1));
    origin_ = lo_all;
    for (int d = 0; d < 3; ++d) dims_[d] = int(std::floor((hi_all[d] - lo_all[d]) / cell_)) + 1;
    start_.assign(std::size_t(dims_[0]) * std::size_t(dims_[1]) * std::size_t(dims_[2]) + 1, 0);
    const auto each_cell = [&](const std::pair<Vec3, Vec3>& box, auto&& f) {
      const auto a = cell_of(box.first), b = cell_of(box.second);
      for (int i = a[0]; i <= b[0]; ++i)
        for (int j = a[1]; j <= b[1]; ++j)
          for (int k = a[2]; k <= b[2]; ++k) f(index(i, j, k));
    };
    for (const auto& box : boxes) each_cell(box, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    entries_.resize(std::size_t(start_.back()));
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t b = 0; b < boxes.size(); ++b)
      each_cell(boxes[b], [&](std::size_t c) { entries_[std::size_t(fill[c]++)] = kept[b]; });
  }
  bool empty() const { return entries_.empty(); }

  // Calls f(triangle) for the triangles binned in the 27 cells around p (some more than once).
  template <class F>
  void near(const Vec3& p, F&& f) const {
    const std::array<int, 3> c = cell_of(p);
    for (int i = std::max(0, c[0] - 1); i <= std::min(dims_[0] - 1, c[0] + 1); ++i)
      for (int j = std::max(0, c[1] - 1); j <= std::min(dims_[1] - 1, c[1] + 1); ++j)
        for (int k = std::max(0, c[2] - 1); k <= std::min(dims_[2] - 1, c[2] + 1); ++k) {
          const std::size_t cell = index(i, j, k);
          for (int e = start_[cell]; e < start_[cell + 1]; ++e) f(entries_[std::size_t(e)]);
        }
  }

 private:
  static constexpr int max_cells_a_side = 32;
  // Cell coordinates, clamped just outside the block (a point there still sees its edge cells).
  std::array<int, 3> cell_of(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d)
      c[d] = int(std::clamp(std::floor((p[d] - origin_[d]) / cell_), -2.0, double(dims_[d]) + 1.0));
    return c;
  }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(i) * std::size_t(dims_[1]) + std::size_t(j)) * std::size_t(dims_[2]) + std::size_t(k);
  }

  double cell_ = 1;
  Vec3 origin_ = Vec3::Zero();
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<int> start_;    // CSR over the cells
  std::vector<int> entries_;  // triangles
};

// The nodes of `guest` near `host` (shifted by -shift): the closest distance to the host's
// triangles, and the deepest inside them.
void search(const Positions& x, const CapsuleNodes& guest, const Sphere& guest_sphere, const CapsuleNodes& host,
            const SurfaceTopology& topo, const Sphere& host_sphere, const Vec3& shift, double h, int guest_id,
            int host_id, ContactMeasure& m) {
  const TriangleCells cells(x, host, shift, guest_sphere, h);
  if (cells.empty()) return;
  const auto& tris = *host.tris;
  for (std::size_t p = guest.first; p < guest.first + guest.count; ++p) {
    if ((x[p] - host_sphere.centre).norm() > host_sphere.radius + h) continue;
    double best = std::numeric_limits<double>::infinity();
    int best_t = -1;
    NearestOnTriangle best_n;
    cells.near(x[p], [&](int t) {
      const Triangle& tri = tris[std::size_t(t)];
      const NearestOnTriangle n = nearest_on_triangle(x[p], x[tri[0]] - shift, x[tri[1]] - shift, x[tri[2]] - shift);
      const double d = (x[p] - n.point).squaredNorm();
      if (d < best) best = d, best_t = t, best_n = n;
    });
    if (best_t < 0) continue;
    best = std::sqrt(best);
    if (!(best <= h)) continue;  // beyond the cells' sure reach: not measured
    const bool inside = (x[p] - best_n.point).dot(pseudo_normal(x, host, topo, best_t, best_n.feature)) < 0;
    if (!inside) {
      if (best < m.gap) m.gap = best, m.capsule_a = guest_id, m.capsule_b = host_id;
      continue;
    }
    m.gap = 0, m.capsule_a = guest_id, m.capsule_b = host_id;
    if (best > inside_tolerance_h * h && best > m.penetration) {
      m.penetration = best;
      m.inside_node = long(p - guest.first);
      m.inside_capsule = guest_id;
      m.host_capsule = host_id;
    }
  }
}

SurfaceTopology topology_of(const CapsuleNodes& c) {
  SurfaceTopology topo;
  topo.corners = corner_slots(*c.tris, c.count, c.first);
  topo.across = edge_neighbours(*c.tris).across;
  // An open mesh (not one of ours) has no neighbour there: the face's own normal, twice.
  for (std::size_t i = 0; i < topo.across.size(); ++i)
    if (topo.across[i] < 0) topo.across[i] = int(i / 3);
  return topo;
}

}  // namespace

void ClosestApproach::update(const ContactMeasure& m, double time) {
  if (!(m.gap < gap)) return;
  gap = m.gap;
  t = time;
  capsule_a = std::min(m.capsule_a, m.capsule_b);
  capsule_b = std::max(m.capsule_a, m.capsule_b);
}

void ClosestApproach::save(StateWriter& w) const {
  w.real(gap);  // infinite before any approach: the archive keeps a double's bytes
  w.real(t);
  w.integer(capsule_a);
  w.integer(capsule_b);
}

void ClosestApproach::load(StateReader& r) {
  gap = r.real();
  t = r.real();
  capsule_a = int(r.integer());
  capsule_b = int(r.integer());
}

void ContactSchedule::save(StateWriter& w) const {
  w.real(travel);
  w.real(slack);
}

void ContactSchedule::load(StateReader& r) {
  travel = r.real();
  slack = r.real();
}

CapsuleContact::CapsuleContact(std::vector<CapsuleNodes> capsules, double box, double h)
    : capsules_(std::move(capsules)), box_(box), h_(h) {
  for (const auto& c : capsules_) topology_.push_back(topology_of(c));
}

ContactMeasure CapsuleContact::measure(const Positions& x) const {
  ContactMeasure m;
  std::vector<Sphere> spheres;
  for (const auto& c : capsules_) spheres.push_back(bounding_sphere(x, c));
  // Each capsule against its own periodic images (a capsule stretched to the box's size): the
  // 26 nearest, whichever its bounding sphere comes within h of. The capsule's nodes against the
  // image at -s and against the one at +s are the two directions of the pair (capsule, image at -s).
  for (std::size_t a = 0; a < capsules_.size(); ++a)
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const Vec3 shift = box_ * Vec3(i, j, k);
          if ((i == 0 && j == 0 && k == 0) || shift.norm() > 2 * spheres[a].radius + h_) continue;
          Sphere image = spheres[a];
          image.centre -= shift;
          search(x, capsules_[a], spheres[a], capsules_[a], topology_[a], image, shift, h_, int(a), int(a), m);
        }
  for (std::size_t a = 0; a < capsules_.size(); ++a)
    for (std::size_t b = a + 1; b < capsules_.size(); ++b) {
      const Vec3 shift = nearest_image_shift(spheres[a].centre, spheres[b].centre, box_);
      Sphere b_here = spheres[b];
      b_here.centre -= shift;
      if ((b_here.centre - spheres[a].centre).norm() > spheres[a].radius + spheres[b].radius + h_) continue;
      // a's nodes against b (shifted next to a), and b's against a (a shifted next to b).
      search(x, capsules_[a], spheres[a], capsules_[b], topology_[b], b_here, shift, h_, int(a), int(b), m);
      Sphere a_there = spheres[a];
      a_there.centre += shift;
      search(x, capsules_[b], spheres[b], capsules_[a], topology_[a], a_there, -shift, h_, int(b), int(a), m);
    }
  return m;
}

}  // namespace ghostflow::sim
