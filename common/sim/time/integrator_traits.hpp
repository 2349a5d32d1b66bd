#pragma once
// Every time integrator once, with what the rest of the house asks of it: its spec name, its order
// in dt, its velocity evaluations a step, whether it solves a linear system each stage (and the
// coefficient of dt in that system), whether a Navier-Stokes fluid can run it, the cap dt auto
// puts on gamma_dot dt for accuracy, the name a failure gives its step, and how to make it. dt
// auto, the companion run, the cost model, the planner, the spec layer and the failure messages
// read this table, never a switch of their own: a new integrator is one file and one row.
#include "sim/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ghostflow::sim {

class TimeIntegrator;

struct IntegratorTraits {
  Integrator id;
  const char* name;            // its spec name (numerics.integrator)
  int order;                   // formal order in dt
  int evaluations;             // velocity evaluations a step (stages)
  bool linearly_implicit;      // each stage solves a linear system with the membrane's Jacobian
  double solve_shift;          // that system is I - solve_shift * dt * J (1 when explicit)
  bool stokes_only;            // a Navier-Stokes fluid advances once a step: it cannot run it
  double accuracy_cap;         // dt auto's cap on gamma_dot dt (the measured D errors: time_step_choice.hpp)
  const char* step_name;       // how a failure message names its step
  std::unique_ptr<TimeIntegrator> (*make)(const NumericsSpec&);
};

// In the order the spec lists them.
const std::vector<IntegratorTraits>& integrator_table();
// Throws std::invalid_argument for an integrator that has no row.
const IntegratorTraits& integrator_traits(Integrator i);
// The names of the integrators whose traits satisfy `keep`, as a phrase for messages: "a, b and c".
std::string integrator_names_where(bool (*keep)(const IntegratorTraits&));
// The steps that solve a linear system with the membrane's Jacobian (semi_implicit.hpp): Stokes only.
inline bool linearly_implicit(Integrator i) { return integrator_traits(i).linearly_implicit; }

// For tests: a row of an integrator of their own (an id no built-in one has), seen by everything
// that reads the table from then on. Not thread-safe: before any run.
void add_integrator_row(const IntegratorTraits& row);

}  // namespace ghostflow::sim
