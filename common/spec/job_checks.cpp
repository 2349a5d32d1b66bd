#include "job_checks.hpp"

#include "job_fields.hpp"
#include "job_spec.hpp"
#include "json_input.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/time/inertia_limits.hpp"
#include "sim/fluid/periodic_grid.hpp"
#include "sim/time/time_step_choice.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <string_view>

namespace ghostflow::spec {

namespace {

// Where capsule i's paths are in the job: "/capsule" for the one-capsule shorthand.
std::string capsule_path(std::size_t i, bool several) {
  return several ? "/capsules/" + std::to_string(i) : std::string("/capsule");
}

}  // namespace

// The explicit advection of a Navier-Stokes run is stable only below a time step that falls with
// the Reynolds number (sim/inertia_limits.hpp): refuse what cannot be stable.
void check_inertia(FieldReader& r, const sim::Scene& s) {
  const sim::InertiaLimits in = sim::inertia_limits(s);
  if (s.time.dt > in.dt_max())
    r.error(doc::dt.path, "unstable_time_step",
            "with reynolds " + format_number(s.flow.reynolds) + " and a shear of speed up to " + format_number(in.speed) +
                " the explicit advection is stable only for dt <= " + format_number(in.dt_max()) +
                " (2/(reynolds U^2) = " + format_number(in.dt_advective) + ", h/U = " + format_number(in.dt_cfl) +
                "; got " + format_given(s.time.dt) + "): reduce dt or reynolds");
}

// "dt": "auto" is resolved by the run (sim/time_step_choice.hpp); the job is admitted on the
// prediction of the same rule with the explicit limit's rule of thumb, which the dry run reports
// and the step limit is checked against.
void check_auto_time_step(FieldReader& r, sim::Scene& s) {
  const sim::TimeStepChoice c = sim::predict_time_step(s);
  s.time.dt = c.dt;
  const double steps = std::ceil(s.time.end / c.dt);
  if (steps <= max_steps) return;
  r.error(doc::dt.path, "too_many_steps",
          "\"auto\" picks dt = " + format_number(c.dt) + " (" + c.limited_by + "; the explicit limit is about " +
              format_number(c.explicit_limit) + "), so end/dt = " + format_number(steps) + " steps exceeds the limit of " +
              format_number(max_steps) +
              (sim::linearly_implicit(s.numerics.integrator) ? "; shorten end"
                                                             : "; use numerics.integrator semi_implicit (stiff membranes), or shorten end"));
}

// Each capsule plus the delta kernel's reach (4 grid spacings) must fit in one period, or the
// membrane would feel its own periodic image through the kernel.
void check_box(FieldReader& r, const sim::Scene& s) {
  const double h = s.domain.box / s.domain.grid;
  if (!(h <= sim::max_grid_spacing)) {
    r.error(doc::box.path, "out_of_range",
            "box / grid = h = " + format_number(h) + " a is coarser than " + format_number(sim::max_grid_spacing) +
                " a: the kernel (4 h wide) would not resolve the capsule at all; refine grid or shrink box");
    return;
  }
  for (const auto& c : s.capsules) {
    const double extent = capsule_extent(c.shape);
    const double needed = extent + 4 * h;
    if (!(needed < s.domain.box)) {
      r.error(doc::box.path, "box_too_small",
              "box " + format_number(s.domain.box) + " must exceed the capsule extent " + format_number(extent) +
                  " plus 4 grid spacings (" + format_number(4 * h) + "): " + format_number(needed) +
                  "; enlarge box or refine grid");
      return;
    }
  }
}

// Capsules moved off the placement point must not overlap at t = 0 (periodic images included),
// nor reach the force planes (near y = 0, where the shear is driven): checked with each capsule's
// bounding sphere (radius extent/2) plus the kernel's half-width 2h, so conservative for
// non-spherical shapes.
void check_placement(FieldReader& r, const sim::Scene& s, bool several) {
  const double L = s.domain.box, h = L / s.domain.grid;
  const double y0 = 0.5 * L + 0.5 * h;  // about the placement point's y (the driver puts it there)
  for (std::size_t i = 0; i < s.capsules.size(); ++i) {
    const auto& a = s.capsules[i];
    const double ra = 0.5 * capsule_extent(a.shape);
    const std::string where = child_path(capsule_path(i, several), "center");
    // x and z are periodic: any centre is one within the half box, and far beyond it the node
    // positions lose their digits.
    if (!(std::abs(a.center[0]) <= 0.5 * L && std::abs(a.center[2]) <= 0.5 * L)) {
      r.error(where, "out_of_range",
              "x and z are periodic with the box " + format_number(L) + ": keep |center x| and |center z| within " +
                  format_number(0.5 * L) + " (got [" + format_number(a.center[0]) + ", " + format_number(a.center[1]) +
                  ", " + format_number(a.center[2]) + "])");
      continue;
    }
    if (a.center != std::array<double, 3>{0, 0, 0}) {
      const double lo = y0 + a.center[1] - ra - 2 * h, hi = y0 + a.center[1] + ra + 2 * h;
      if (!(lo > h && hi < L))
        r.error(where, "out_of_range",
                "the capsule reaches y in [" + format_number(lo) + ", " + format_number(hi) + "], across the force planes at "
                "y = 0 and " + format_number(h) + " (the box is [0, " + format_number(L) + "]): keep |center y| + " +
                format_number(ra + 2 * h) + " within the half box");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const auto& b = s.capsules[j];
      const double rb = 0.5 * capsule_extent(b.shape);
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = a.center[k] - b.center[k];
        d -= L * std::round(d / L);  // nearest periodic image
        d2 += d * d;
      }
      const double needed = ra + rb + 2 * h;
      if (std::sqrt(d2) < needed) {
        r.error(where, "overlapping_capsules",
                "capsule " + std::to_string(i) + " starts " + format_number(std::sqrt(d2)) + " from capsule " +
                    std::to_string(j) + " (nearest periodic image); their bounding spheres and the kernel need " +
                    format_number(needed));
        break;
      }
    }
  }
}

// A name shows up in file names, log lines and web pages: a small safe alphabet keeps it inert in
// all of them (no path separators, quotes, control characters or markup).
void check_name(FieldReader& r, const std::string& name) {
  const auto allowed = [](unsigned char c) {
    return std::isalnum(c) || c == ' ' || std::string_view("._-+=,:()").find(char(c)) != std::string_view::npos;
  };
  if (name.empty()) {
    r.error(r.path_of(doc::name), "invalid_name", "must not be empty");
    return;
  }
  for (std::size_t i = 0; i < name.size(); ++i)
    if (!allowed(static_cast<unsigned char>(name[i]))) {
      r.error(r.path_of(doc::name), "invalid_name",
              "byte " + std::to_string(i) + " ('" + quote_excerpt(name, i, 1) +
                  "') is not allowed: use letters, digits, space and . _ - + = , : ( )");
      return;
    }
}

// Snapshots are whole meshes: their count times the node count bounds what a job writes to disk.
void check_snapshot_volume(FieldReader& r, const sim::Scene& s) {
  double nodes = 0;
  for (const auto& c : s.capsules) nodes += 6.0 * c.mesh.n * c.mesh.n + 2;
  const double volume = nodes * double(s.outputs.snapshot_times.size());
  if (volume > max_snapshot_nodes)
    r.error(doc::snapshot_times.path, "too_much_output",
            std::to_string(s.outputs.snapshot_times.size()) + " snapshots of " + format_number(nodes) +
                " nodes exceed the limit of " + format_number(max_snapshot_nodes) +
                " snapshot nodes; ask for at most " + std::to_string(std::size_t(max_snapshot_nodes / nodes)) +
                " snapshots");
}

}  // namespace ghostflow::spec
