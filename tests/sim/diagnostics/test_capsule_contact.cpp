// The contact watch of several capsules: the gap between two spheres is the distance between
// their surfaces (to the mesh's node spacing), across the periodic boundary too; a node pushed
// into the other sphere is found, one on its surface is not; far-apart capsules cost no search.
#include "sim/diagnostics/capsule_contact.hpp"
#include "sim/membrane/mesh.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::sim;

namespace {

// Two unit spheres (n = 12) centred at `a` and `b`, one node array; their triangles in the
// global numbering.
struct Pair {
  Positions x;
  std::vector<Triangle> tris0, tris1;
  std::size_t count = 0;
  Pair(const Vec3& a, const Vec3& b) {
    const TriMesh s = make_cubed_sphere(12, 1.0);
    count = s.nodes.size();
    for (const auto& p : s.nodes) x.push_back(p + a);
    for (const auto& p : s.nodes) x.push_back(p + b);
    tris0 = s.tris;
    for (auto t : s.tris) {
      for (int& v : t) v += int(count);
      tris1.push_back(t);
    }
  }
  CapsuleContact watch(double box, double h) const {
    return CapsuleContact({{0, count, &tris0}, {count, count, &tris1}}, box, h);
  }
};

}  // namespace

TEST_CASE("the gap between two spheres is the distance between their surfaces", "[contact]") {
  // Surfaces 0.2 a apart along x; the nodes nearest each other are the faces' centres, which the
  // cubed sphere has on the axes.
  const Pair p(Vec3(0, 0, 0), Vec3(2.2, 0, 0));
  const ContactMeasure m = p.watch(16.0, 0.25).measure(p.x);
  CHECK(m.gap == Approx(0.2).margin(1e-9));
  CHECK(std::min(m.capsule_a, m.capsule_b) == 0);
  CHECK(std::max(m.capsule_a, m.capsule_b) == 1);
  CHECK_FALSE(m.interpenetrated());
}

TEST_CASE("the gap is measured to the nearest periodic image", "[contact]") {
  // 7.8 a apart in an 8 a box: 0.2 a apart through the boundary, surfaces overlapping by 1.8 a.
  const Pair p(Vec3(-3.9, 0, 0), Vec3(3.9, 0, 0));
  const ContactMeasure m = p.watch(8.0, 0.25).measure(p.x);
  CHECK(m.interpenetrated());  // each sphere's image reaches 1.8 a into the other
  const Pair apart(Vec3(-3.0, 0, 0), Vec3(3.0, 0, 0));  // 2 a apart, surface gap 0 through the boundary
  CHECK(apart.watch(8.0, 0.25).measure(apart.x).gap == Approx(0.0).margin(1e-9));
}

TEST_CASE("pairs further apart than h are not searched: the gap stays unmeasured", "[contact]") {
  const Pair p(Vec3(0, 0, 0), Vec3(2.5, 0, 0));  // surfaces 0.5 a apart, h = 0.25
  const ContactMeasure m = p.watch(16.0, 0.25).measure(p.x);
  CHECK(std::isinf(m.gap));
  CHECK_FALSE(m.interpenetrated());
}

TEST_CASE("a node pushed into the other capsule is found with its depth, and one touching it is not inside", "[contact]") {
  Pair p(Vec3(0, 0, 0), Vec3(2.05, 0, 0));
  // Capsule 0's node on +x (the face centre at (1, 0, 0)) pushed 0.1 a into capsule 1.
  std::size_t tip = 0;
  for (std::size_t i = 0; i < p.count; ++i)
    if (p.x[i].x() > p.x[tip].x()) tip = i;
  REQUIRE(p.x[tip].x() == Approx(1.0));
  CHECK_FALSE(p.watch(16.0, 0.25).measure(p.x).interpenetrated());
  p.x[tip].x() = 1.15;
  const ContactMeasure m = p.watch(16.0, 0.25).measure(p.x);
  REQUIRE(m.interpenetrated());
  CHECK(m.inside_capsule == 0);
  CHECK(m.host_capsule == 1);
  CHECK(m.inside_node == long(tip));
  CHECK(m.penetration == Approx(0.1).margin(1e-3));  // to the triangles around the other's vertex there
  // 0.02 a inside: below a tenth of h, so not counted.
  p.x[tip].x() = 1.07;
  CHECK_FALSE(p.watch(16.0, 0.25).measure(p.x).interpenetrated());
}

TEST_CASE("a single capsule has no contact to watch", "[contact]") {
  const TriMesh s = make_cubed_sphere(12, 1.0);
  const CapsuleContact watch({{0, s.nodes.size(), &s.tris}}, 4.0, 0.25);
  const ContactMeasure m = watch.measure(s.nodes);
  CHECK(std::isinf(m.gap));
  CHECK_FALSE(m.interpenetrated());
}

TEST_CASE("the closest approach keeps the smallest gap and its time through a checkpoint", "[contact]") {
  ClosestApproach c;
  ContactMeasure near;
  near.gap = 0.3, near.capsule_a = 1, near.capsule_b = 0;
  c.update(near, 2.0);
  ContactMeasure farther = near;
  farther.gap = 0.5;
  c.update(farther, 3.0);
  CHECK(c.gap == 0.3);
  CHECK(c.t == 2.0);
  CHECK(c.capsule_a == 0);
  CHECK(c.capsule_b == 1);
  StateWriter w;
  c.save(w);
  StateReader r(w.bytes());
  ClosestApproach back;
  back.load(r);
  CHECK(back.gap == 0.3);
  CHECK(back.t == 2.0);
  CHECK(back.capsule_b == 1);
  ClosestApproach none, none_back;
  StateWriter w2;
  none.save(w2);
  StateReader r2(w2.bytes());
  none_back.load(r2);
  CHECK(std::isinf(none_back.gap));
}

TEST_CASE("a node just above a coarse element's far corner is outside, and just below it inside", "[contact]") {
  // Coarse spheres (n = 2, edges about 0.8 a), where a nodal normal at the nearest node would
  // read a point just above a face's far part as inside: the distance to the triangles and their
  // pseudo-normals do not. The second sphere is moved rigidly so that its node facing the first
  // lies on the point tested, its body away from the first.
  const TriMesh coarse = make_cubed_sphere(2, 1.0);
  const std::size_t count = coarse.nodes.size();
  std::vector<Triangle> tris1;
  for (auto t : coarse.tris) {
    for (int& v : t) v += int(count);
    tris1.push_back(t);
  }
  const CapsuleContact watch({{0, count, &coarse.tris}, {count, count, &tris1}}, 32.0, 0.5);
  const auto with_guest_tip_at = [&](const Vec3& point, const Vec3& away) {
    std::size_t tip = 0;  // the second sphere's node most against `away`
    for (std::size_t i = 0; i < count; ++i)
      if (coarse.nodes[i].dot(away) < coarse.nodes[tip].dot(away)) tip = i;
    Positions x = coarse.nodes;
    for (const auto& p : coarse.nodes) x.push_back(p - coarse.nodes[tip] + point);
    return x;
  };
  int inside_wrongly = 0, missed = 0;
  for (const Triangle& t : coarse.tris) {
    const Vec3 a = coarse.nodes[t[0]], b = coarse.nodes[t[1]], c = coarse.nodes[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 on = 0.8 * a + 0.1 * b + 0.1 * c;  // near the face's corner a
    inside_wrongly += watch.measure(with_guest_tip_at(on + 0.01 * n, n)).interpenetrated() ? 1 : 0;
    missed += watch.measure(with_guest_tip_at(on - 0.1 * n, n)).interpenetrated() ? 0 : 1;
  }
  CHECK(inside_wrongly == 0);
  CHECK(missed == 0);
}

TEST_CASE("a capsule stretched to the box's size meets its own periodic image", "[contact]") {
  // A sphere stretched along x to 3.9 a in a 4 a box: 0.1 a from its image through the boundary;
  // to 4.2 a, 0.2 a inside it.
  TriMesh s = make_cubed_sphere(12, 1.0);
  const auto stretched = [&](double length) {
    Positions x = s.nodes;
    for (auto& p : x) p.x() *= 0.5 * length;
    return x;
  };
  const CapsuleContact watch({{0, s.nodes.size(), &s.tris}}, 4.0, 0.25);
  const ContactMeasure near = watch.measure(stretched(3.9));
  CHECK(near.gap == Approx(0.1).margin(1e-9));
  CHECK(near.capsule_a == 0);
  CHECK(near.capsule_b == 0);
  CHECK_FALSE(near.interpenetrated());
  const ContactMeasure across = watch.measure(stretched(4.2));
  REQUIRE(across.interpenetrated());
  CHECK(across.inside_capsule == 0);
  CHECK(across.host_capsule == 0);
  CHECK(std::isinf(watch.measure(stretched(2.0)).gap));  // a lone sphere in its box: nothing near
}
