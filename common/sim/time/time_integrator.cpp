#include "sim/time/time_integrator.hpp"

#include "sim/time/integrator_traits.hpp"

#include <stdexcept>

namespace ghostflow::sim {

void ForwardEuler::end_step(VelocityField& field, Positions& x, double dt) {
  for (std::size_t n = 0; n < x.size(); ++n) x[n] += dt * u_[n];
  field.end_step();
}

void Heun::end_step(VelocityField& field, Positions& x, double dt) {
  x_stage_.resize(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) x_stage_[n] = x[n] + dt * u_[n];
  field.velocity(x_stage_, u2_, u2_mem_);
  for (std::size_t n = 0; n < x.size(); ++n) x[n] += 0.5 * dt * (u_[n] + u2_[n]);
  field.end_step();
}

void VelocityField::linear_response(const Positions&, const std::vector<Vec3>&, std::vector<Vec3>&) {
  throw std::logic_error("this velocity field has no linearisation for an implicit step");
}

std::unique_ptr<TimeIntegrator> make_time_integrator(const NumericsSpec& numerics) {
  return integrator_traits(numerics.integrator).make(numerics);
}

}  // namespace ghostflow::sim
