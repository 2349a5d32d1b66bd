#include "sim/time/time_step_choice.hpp"

#include "sim/membrane/force_term_kinds.hpp"
#include "sim/time/inertia_limits.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/time/stable_dt_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ghostflow::sim {

namespace {

constexpr double stability_safety = 0.8;
constexpr double first_order_fraction = 0.25, second_order_fraction = 1.0;

constexpr double solver_factor = 1000;
// The measured scaling laws of the explicit limit (docs/results.md#stability, docs/method.md#bending).
constexpr double elastic_limit_constant = 41, bending_limit_constant = 11;

}  // namespace

double membrane_time_scale(const Scene& sc) {
  double tau = std::numeric_limits<double>::infinity();
  for (const auto& c : sc.capsules)
    for (const ForceTermKind* kind : kinds_of(c.membrane)) tau = std::min(tau, kind->time_scale(c.membrane));
  return tau;
}

double accuracy_time_step(const Scene& sc) {
  const double tau = membrane_time_scale(sc);
  // The cap on gamma_dot dt is the integrator's (the measured D errors behind it: time_step_choice.hpp).
  const IntegratorTraits& i = integrator_traits(sc.numerics.integrator);
  return std::min((i.order >= 2 ? second_order_fraction : first_order_fraction) * tau, i.accuracy_cap);
}

double rule_of_thumb_explicit_limit(const Scene& sc) {
  const double h = sc.domain.box / sc.domain.grid;
  double limit = std::numeric_limits<double>::infinity();
  for (const auto& c : sc.capsules) {
    const auto& m = c.membrane;
    // Each of its terms' stiffness (force_term_kinds.hpp; a global area penalty counts as a local
    // area modulus of the same size: on the cases measured its own limit is about 4 times looser,
    // 8.2e-6 against 1.85e-6 for k_A = 2.8e6 eta gamma_dot a on 32^3, so the prediction errs
    // towards more steps, never fewer). An inflated membrane is stretched by 1 + inflation in
    // both directions: the incremental area stiffness of a law with an area term grows about as
    // its fourth power (area^2 in the current configuration), which the rule takes for every law,
    // on the safe side.
    double in_plane = 0, bending = 0;
    for (const ForceTermKind* kind : kinds_of(m)) {
      in_plane += kind->in_plane_stiffness(m);
      bending += kind->bending_stiffness(m);
    }
    const double prestress = std::pow(1 + m.inflation, 4);
    limit = std::min(limit, elastic_limit_constant * h / (prestress * in_plane));
    if (bending > 0) limit = std::min(limit, bending_limit_constant * h * h * h / bending);
  }
  return limit;
}

TimeStepChoice choose_time_step(const Scene& sc, double explicit_limit, std::string explicit_limit_source) {
  TimeStepChoice c;
  c.automatic = true;
  c.explicit_limit = explicit_limit;
  c.explicit_limit_source = std::move(explicit_limit_source);
  c.accuracy_limit = accuracy_time_step(sc);
  double dt = c.accuracy_limit;
  c.limited_by = "accuracy";
  const auto bound = [&](double limit, const char* why) {
    if (limit > 0 && limit < dt) {
      dt = limit;
      c.limited_by = why;
    }
  };
  if (linearly_implicit(sc.numerics.integrator)) {
    c.solver_limit = solver_factor * explicit_limit;
    bound(c.solver_limit, "solver");
  } else {
    bound(stability_safety * explicit_limit, "stability");
  }
  if (sc.flow.reynolds > 0) {
    c.inertia_limit = inertia_limits(sc).dt_max();
    bound(stability_safety * c.inertia_limit, "inertia");
  }
  // No step longer than the run: a run shorter than half of one would take no step at all.
  bound(sc.time.end, "duration");
  // Samples fall on steps: every / k with k whole (the small slack keeps an exact fit exact).
  const double every = sc.outputs.every;
  if (every > 0 && std::isfinite(dt)) dt = every / std::ceil(every / dt - 1e-9);
  c.dt = dt;
  return c;
}

namespace {

TimeStepChoice the_jobs_own(const Scene& sc) {
  TimeStepChoice c;
  c.dt = sc.time.dt;
  c.limited_by = "job";
  return c;
}

}  // namespace

TimeStepChoice resolve_time_step(const Scene& sc, CoupledSystem& sys, const Positions& x) {
  if (!sc.time.dt_auto) return the_jobs_own(sc);
  return choose_time_step(sc, estimate_stable_dt(sys, x).dt_max, "power_iteration");
}

TimeStepChoice resolve_time_step(const Scene& sc) {
  if (!sc.time.dt_auto) return the_jobs_own(sc);
  return choose_time_step(sc, estimate_stable_dt(sc).dt_max, "power_iteration");
}

TimeStepChoice predict_time_step(const Scene& sc) {
  if (!sc.time.dt_auto) return the_jobs_own(sc);
  return choose_time_step(sc, rule_of_thumb_explicit_limit(sc), "rule_of_thumb");
}

}  // namespace ghostflow::sim
