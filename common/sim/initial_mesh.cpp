// Where the capsule starts: its reference shape scaled to the reference radius a = 1, centred on
// the zero-velocity plane of the driver (so it does not drift along the flow).
#include "geometry.hpp"
#include "shear_driver.hpp"
#include "simulation.hpp"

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

TriMesh build_initial_mesh(const Scene& sc) {
  TriMesh mesh;
  switch (sc.shape.type) {
    case ShapeType::sphere: mesh = make_cubed_sphere(sc.mesh.n, 1.0); break;
    case ShapeType::spheroid: {
      const double r_eq = sc.shape.reference_radius == ReferenceRadius::equal_area
                              ? spheroid_equal_area_radius(sc.shape.aspect)
                              : spheroid_equal_volume_radius(sc.shape.aspect);
      mesh = make_spheroid(sc.mesh.n, 1.0 / r_eq, sc.shape.aspect, sc.shape.tilt_deg);
      break;
    }
    case ShapeType::biconcave:
      mesh = make_biconcave(sc.mesh.n, biconcave_rim_radius(sc.shape.reference_radius),
                            sc.shape.tilt_deg);
      break;
  }
  const PeriodicGrid g(sc.domain.grid, sc.domain.box);
  const ShearDriver driver(sc.flow.driver, g, sc.numerics.symbols, sc.numerics.kernel,
                           sc.flow.shear_rate);
  translate(mesh, Vec3(0.5 * g.box, driver.zero_velocity_y(), 0.5 * g.box));
  return mesh;
}

}  // namespace ghostflow::sim
