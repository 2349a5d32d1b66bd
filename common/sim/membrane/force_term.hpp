#pragma once
// One term of the membrane's energy, and the forces it exerts on the fluid (IBAMR's
// IBLagrangianForceStrategy, our names). The terms of a run are summed into one force vector by
// MembraneForces (membrane_forces.hpp): the elastic FEM (elastic_fem.hpp), the area term on node
// patches (nodal_area.hpp), Helfrich bending (helfrich_bending.hpp), a global area penalty
// (global_area.hpp). A term works on the global node array of the run and adds into the entries
// of its own capsule's nodes only, so that several capsules share one pass of spreading and
// interpolation.
//
// Adding a term (a wall or contact repulsion, a volume penalty) is one new file deriving from
// ForceTerm, its row in force_term_kinds.cpp (when it applies, its stiffness, its energy column)
// and its spec declaration.
#include "sim/types.hpp"

#include <string>
#include <vector>

namespace ghostflow::sim {

class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  // Short name: "elastic", "bending". Also the key of its energy in an energy breakdown.
  virtual std::string name() const = 0;
  // Adds F = -dE/dX of this term into `force` (sized to the global node count).
  virtual void add_forces(const Positions& x, std::vector<Vec3>& force) = 0;
  virtual double energy(const Positions& x) const = 0;
  // Adds the derivative of the force along `v`, dF = -H(x) v (H the Hessian of the energy), into
  // `out`. The implicit step and the stable-dt estimate need it. The default differentiates
  // add_forces centrally (two force evaluations, relative error ~1e-8); a term that knows its
  // Hessian overrides it.
  virtual void add_force_derivative(const Positions& x, const std::vector<Vec3>& v, std::vector<Vec3>& out);

 private:
  Positions xp_, xm_;  // scratch of the default derivative
  std::vector<Vec3> fp_, fm_;
};

}  // namespace ghostflow::sim
