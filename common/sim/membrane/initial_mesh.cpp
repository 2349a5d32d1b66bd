// Where the capsules start: each reference shape scaled to the reference radius a = 1 and placed
// at its center relative to the placement point, the box centre moved onto the zero-velocity plane
// of the driver (so that a lone capsule does not drift along the flow).
#include "sim/membrane/initial_mesh.hpp"

#include "sim/membrane/geometry.hpp"
#include "sim/fluid/shear_driver.hpp"

#include <cmath>

namespace ghostflow::sim {
namespace {

double biconcave_rim_radius(ReferenceRadius ref) {
  if (ref == ReferenceRadius::equal_area) return std::sqrt(4.0 * M_PI / biconcave_unit_rim_area());
  static const double unit_volume = [] {
    const TriMesh m = make_biconcave(48, 1.0, 0.0);
    return enclosed_volume(m.nodes, m.tris);
  }();
  return std::cbrt(4.0 * M_PI / 3.0 / unit_volume);
}

}  // namespace

std::vector<TriMesh> build_capsule_meshes(const Scene& sc) {
  const PeriodicGrid g(sc.domain.grid, sc.domain.box);
  const ShearDriver driver(sc.flow.driver, g, sc.numerics.symbols, sc.numerics.kernel,
                           sc.flow.shear_rate);
  const Vec3 placement(0.5 * g.box, driver.zero_velocity_y(), 0.5 * g.box);
  std::vector<TriMesh> meshes;
  for (const CapsuleSpec& c : sc.capsules) {
    TriMesh mesh;
    switch (c.shape.type) {
      case ShapeType::sphere: mesh = make_cubed_sphere(c.mesh.n, 1.0); break;
      case ShapeType::spheroid: {
        const double r_eq = c.shape.reference_radius == ReferenceRadius::equal_area
                                ? spheroid_equal_area_radius(c.shape.aspect)
                                : spheroid_equal_volume_radius(c.shape.aspect);
        mesh = make_spheroid(c.mesh.n, 1.0 / r_eq, c.shape.aspect, c.shape.tilt_deg);
        break;
      }
      case ShapeType::biconcave:
        mesh = make_biconcave(c.mesh.n, biconcave_rim_radius(c.shape.reference_radius), c.shape.tilt_deg);
        break;
    }
    translate(mesh, placement + Vec3(c.center[0], c.center[1], c.center[2]));
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

std::vector<TriMesh> rest_shapes(const Scene& sc, const std::vector<TriMesh>& initial) {
  std::vector<TriMesh> rest = initial;
  for (std::size_t c = 0; c < rest.size() && c < sc.capsules.size(); ++c) {
    const double alpha = sc.capsules[c].membrane.inflation;
    if (!(alpha > 0)) continue;
    TriMesh& m = rest[c];
    const Vec3 centre = volume_centroid(m.nodes, m.tris);
    for (Vec3& p : m.nodes) p = centre + (p - centre) / (1 + alpha);
  }
  return rest;
}

TriMesh concatenate(const std::vector<TriMesh>& meshes) {
  TriMesh all;
  for (const TriMesh& m : meshes) {
    const int offset = int(all.nodes.size());
    all.nodes.insert(all.nodes.end(), m.nodes.begin(), m.nodes.end());
    for (const Triangle& t : m.tris) all.tris.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return all;
}

TriMesh build_initial_mesh(const Scene& sc) { return concatenate(build_capsule_meshes(sc)); }

}  // namespace ghostflow::sim
