#include "sim/run/run_failures.hpp"

#include "sim/time/integrator_traits.hpp"
#include "sim/run/message_number.hpp"
#include "sim/time/stable_dt_estimate.hpp"

#include <algorithm>
#include <sstream>

namespace ghostflow::sim {

void fail_unstable(RunSummary& r, const Scene& sc, CoupledSystem& sys, const TriMesh& mesh, long step, double t,
                   const Alarm& alarm) {
  InstabilityReport rep;
  rep.step = step;
  rep.t = t;
  rep.reason = alarm.reason;
  rep.worst_element = alarm.worst_element;
  rep.capsule = alarm.capsule;
  try {
    // About the initial shape, through the run's own chain: the limit the job's dt is measured by.
    rep.dt_stable_estimate = estimate_stable_dt(sys, mesh.nodes).dt_max;
  } catch (const std::exception&) {
    rep.dt_stable_estimate = 0;  // e.g. no memory for a second solver: the diagnosis still stands
  }
  std::ostringstream msg;
  msg << alarm.reason << " at step " << step << " (gamma_dot t = " << t << ")";
  if (alarm.worst_element >= 0)
    msg << ", worst element " << alarm.worst_element
        << (sc.capsules.size() > 1 ? " of capsule " + std::to_string(alarm.capsule) : std::string());
  if (rep.dt_stable_estimate > 0)
    msg << ". The linearised explicit step is stable for dt < " << rep.dt_stable_estimate
        << " (this job has dt = " << sc.time.dt << ")";
  else
    msg << ". The largest stable dt could not be estimated";
  const bool implicit = linearly_implicit(sc.numerics.integrator);
  const double inflation =
      alarm.capsule >= 0 && std::size_t(alarm.capsule) < sc.capsules.size() ? sc.capsules[std::size_t(alarm.capsule)].membrane.inflation : 0.0;
  if (!implicit && rep.dt_stable_estimate > 0 && sc.time.dt > 0.9 * rep.dt_stable_estimate)
    msg << ": reduce dt below about " << 0.8 * rep.dt_stable_estimate;
  else if (alarm.volume_leak && inflation > 0)
    msg << "; fluid has leaked through the membrane, pushed out by the inflated membrane's tension (capsule.membrane."
           "inflation " << inflation << ": the immersed boundary leaks under a pressure jump, which grows with the "
           "inflation and the moduli, area modulus included): lower the inflation, or refine the grid (halving h cut the "
           "leak 2.7 times on the measured case)";
  else if (alarm.volume_leak)
    msg << "; " << (implicit ? "" : "dt is within the linear limit: ") << "fluid has leaked through the membrane (the immersed boundary's "
           "leak, first order in h, grows with the deformation and the length of the run): refine the grid "
           "(halving h about halves it), or end the run sooner";
  else if (implicit)
    msg << "; the " << integrator_traits(sc.numerics.integrator).step_name << " step is not bound by that limit, so the failure is nonlinear: halve dt, or refine "
           "the grid or the mesh";
  else if (std::any_of(sc.capsules.begin(), sc.capsules.end(), [](const CapsuleSpec& c) { return c.membrane.bending.modulus > 0; }))
    msg << "; dt is within the linear limit, so the membrane itself has failed: refine the grid or the mesh, or "
           "lower G";
  else
    msg << "; dt is within the linear limit, so the membrane itself has failed (for example "
           "buckling without bending stiffness): refine the grid or the mesh, lower G, or add bending";
  msg << ".";
  r.status = RunSummary::Status::failed;
  r.error_code = "numerical_instability";
  r.error_message = msg.str();
  r.instability = rep;
}

// A linearly implicit step whose Krylov solve did not reach its tolerance: the step was not taken.
void fail_solve(RunSummary& r, const Scene& sc, long step, double t, const LinearSolveReport& solve) {
  std::ostringstream msg;
  msg << "the " << integrator_traits(sc.numerics.integrator).step_name << " step's linear solve did not converge at step " << step << " (gamma_dot t = " << t
      << "): relative residual " << solve.residual << " after " << solve.iterations
      << " GMRES iterations, tolerance " << sc.numerics.implicit_tolerance << ". The linearisation no longer "
      << "describes the step (the membrane moves too far in one dt): halve dt (this job has dt = " << sc.time.dt
      << "), or raise numerics.implicit_max_iterations (" << sc.numerics.implicit_max_iterations << ").";
  r.status = RunSummary::Status::failed;
  r.error_code = "implicit_solve_failed";
  r.error_message = msg.str();
}

// A capsule's node inside another capsule: the membranes have crossed, which the fluid alone cannot
// prevent once their gap is below the grid spacing (capsule_contact.hpp).
void fail_interpenetration(RunSummary& r, const Scene& sc, double h, long step, double t, const ContactMeasure& m) {
  std::ostringstream msg;
  const std::string host = m.host_capsule == m.inside_capsule ? "its own periodic image"
                                                               : "capsule " + std::to_string(m.host_capsule);
  msg << "capsule " << m.inside_capsule << " has passed into " << host << " at step " << step
      << " (gamma_dot t = " << t << "): its node " << m.inside_node << " is " << message_number(m.penetration)
      << " a inside the other's membrane. The immersed boundary keeps membranes apart only through the fluid, "
      << "which a grid of spacing h = " << message_number(h) << " a cannot resolve in a gap narrower than about h: refine the "
      << "grid (domain.grid " << sc.domain.grid << ") so that the narrowest gap spans several h, stiffen the "
      << "membranes (lower G), or " << (m.host_capsule == m.inside_capsule ? "enlarge the box (domain.box)"
                                                                           : "start the capsules further apart across the streamlines")
      << ".";
  r.status = RunSummary::Status::failed;
  r.error_code = "capsules_interpenetrated";
  r.error_message = msg.str();
  InstabilityReport where;
  where.step = step;
  where.t = t;
  where.reason = "capsules interpenetrated";
  where.capsule = m.inside_capsule;
  r.instability = where;
}

}  // namespace ghostflow::sim
