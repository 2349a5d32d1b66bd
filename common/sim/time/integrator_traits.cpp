#include "sim/time/integrator_traits.hpp"

#include "sim/time/semi_implicit.hpp"
#include "sim/time/time_integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ghostflow::sim {

namespace {

std::unique_ptr<TimeIntegrator> make_euler(const NumericsSpec&) { return std::make_unique<ForwardEuler>(); }
std::unique_ptr<TimeIntegrator> make_heun(const NumericsSpec&) { return std::make_unique<Heun>(); }
std::unique_ptr<TimeIntegrator> make_semi_implicit(const NumericsSpec& n) {
  return std::make_unique<SemiImplicitEuler>(n.implicit_tolerance, n.implicit_max_iterations);
}
std::unique_ptr<TimeIntegrator> make_ros2(const NumericsSpec& n) {
  return std::make_unique<Rosenbrock2>(n.implicit_tolerance, n.implicit_max_iterations);
}

std::vector<IntegratorTraits>& rows() {
  // The accuracy caps are the largest gamma_dot dt whose D error stayed under 1 % in the measured
  // runs (time_step_choice.hpp); ros2's shift is its gamma, 1 + 1/sqrt(2) (semi_implicit.hpp).
  static std::vector<IntegratorTraits> table = {
      {Integrator::euler, "euler", 1, 1, false, 1.0, false, 0.005, "explicit", make_euler},
      {Integrator::rk2, "rk2", 2, 2, false, 1.0, true, 0.04, "rk2", make_heun},
      {Integrator::semi_implicit, "semi_implicit", 1, 1, true, 1.0, true, 0.001, "semi-implicit", make_semi_implicit},
      {Integrator::ros2, "ros2", 2, 2, true, 1 + 1 / std::sqrt(2.0), true, 0.01, "ros2", make_ros2},
  };
  return table;
}

}  // namespace

const std::vector<IntegratorTraits>& integrator_table() { return rows(); }

const IntegratorTraits& integrator_traits(Integrator i) {
  for (const auto& row : rows())
    if (row.id == i) return row;
  throw std::invalid_argument("no time integrator of id " + std::to_string(int(i)));
}

std::string integrator_names_where(bool (*keep)(const IntegratorTraits&)) {
  std::vector<std::string> names;
  for (const auto& row : integrator_table())
    if (keep(row)) names.push_back(row.name);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

void add_integrator_row(const IntegratorTraits& row) {
  for (const auto& r : rows())
    if (r.id == row.id || std::string(r.name) == row.name)
      throw std::invalid_argument(std::string("an integrator ") + row.name + " is in the table already");
  rows().push_back(row);
}

}  // namespace ghostflow::sim
