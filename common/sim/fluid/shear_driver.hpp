#pragma once
// The two ways of driving simple shear u = gamma_dot (y - y0) e_x:
//  - force_planes (the paper): equal and opposite x-forces on two adjacent grid planes j = 0
//    (+x, lower) and j = 1 (-x, upper). In a periodic box this gives a saw-tooth profile. Its
//    amplitude is derived, not copied: the 1D response to a unit dipole is computed with the same
//    Fourier symbols as the fluid, and the plane force is scaled so that the least-squares slope
//    over the central half of the box is exactly gamma_dot (with finite-difference symbols the
//    interior is exactly linear and the force is gamma eta L / h per unit area). Because Stokes is
//    linear, the saw-tooth is the same every step: a Stokes job adds it at the nodes (through the
//    kernel, as the grid velocity would be) instead of spreading and solving it again.
//  - imposed (Stokes only): the exact linear shear evaluated at the nodes, plus the periodic
//    disturbance of the membrane forces; no force planes exist.
#include "sim/coupling/delta_kernel.hpp"
#include "sim/fluid/periodic_grid.hpp"
#include "sim/scene.hpp"
#include "sim/types.hpp"

#include <vector>

namespace ghostflow::sim {

class ShearDriver {
 public:
  ShearDriver(Driver driver, const PeriodicGrid& g, Symbols symbols, KernelType kernel, double rate);

  Driver driver() const { return driver_; }
  // y of the zero-velocity plane: where the capsule is placed so that it does not drift.
  double zero_velocity_y() const { return y0_; }
  // Undisturbed velocity at a node (x component only; y and z are zero).
  double velocity_at(const Vec3& x) const;
  // Saw-tooth profile u_x(j) on the grid planes (force_planes only; empty for imposed).
  const std::vector<double>& profile() const { return profile_; }
  // Plane force density (force per unit volume on each of the two planes) and its planes.
  double plane_force_density() const { return plane_force_; }
  // Adds the plane forces to an x-force array (Navier-Stokes jobs, where the flow is not linear in f).
  void add_plane_forces(double* fx) const;
  long bytes() const { return long(profile_.size() * sizeof(double)); }

 private:
  Driver driver_;
  PeriodicGrid grid_;
  KernelType kernel_;
  double rate_;
  double y0_ = 0;
  double plane_force_ = 0;
  std::vector<double> profile_;
};

}  // namespace ghostflow::sim
