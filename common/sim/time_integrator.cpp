#include "time_integrator.hpp"

#include "semi_implicit.hpp"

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
  switch (numerics.integrator) {
    case Integrator::euler: return std::make_unique<ForwardEuler>();
    case Integrator::rk2: return std::make_unique<Heun>();
    case Integrator::semi_implicit:
      return std::make_unique<SemiImplicitEuler>(numerics.implicit_tolerance, numerics.implicit_max_iterations);
    case Integrator::ros2: return std::make_unique<Rosenbrock2>(numerics.implicit_tolerance, numerics.implicit_max_iterations);
  }
  throw std::invalid_argument("unknown time integrator");
}

}  // namespace ghostflow::sim
