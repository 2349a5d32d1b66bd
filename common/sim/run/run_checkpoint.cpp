#include "sim/run/run_checkpoint.hpp"

#include <stdexcept>

namespace ghostflow::sim {
namespace {

// Bump when anything written changes order or meaning: an older checkpoint is then refused and
// its job runs again from t = 0 instead of resuming from a misread state.
constexpr std::string_view magic = "ghostflow-checkpoint";
// 2: the integrator's state; 3: its first guesses' two-step history; 4: the capsules' closest approach;
// 5: the orientation tracker's D samples in place of its flip times
constexpr std::int64_t format_version = 5;

void write_work(StateWriter& w, const WorkCounters& c) {
  for (const long v : {c.force_evaluations, c.spreads, c.fluid_solves, c.interpolations, c.section_cuts, c.histograms,
                       c.profiles, c.snapshots, c.tank_treading})
    w.integer(v);
}

// The counts of work done; the byte counts are the resumed run's own (the same solver sizes).
void read_work(StateReader& r, WorkCounters& c) {
  for (long* v : {&c.force_evaluations, &c.spreads, &c.fluid_solves, &c.interpolations, &c.section_cuts, &c.histograms,
                  &c.profiles, &c.snapshots, &c.tank_treading})
    *v = long(r.integer());
}

}  // namespace

void write_header(StateWriter& w, const RunCheckpointHeader& h) {
  w.text(magic);
  w.integer(format_version);
  w.integer(h.nodes);
  w.integer(h.capsules);
  w.integer(h.grid);
  w.integer(h.step);
  const TimeStepChoice& ts = h.time_step;
  for (const double v : {ts.dt, ts.explicit_limit, ts.accuracy_limit, ts.solver_limit, ts.inertia_limit}) w.real(v);
  w.integer(ts.automatic ? 1 : 0);
  w.text(ts.explicit_limit_source);
  w.text(ts.limited_by);
  w.real(h.wall_s);
  w.real(h.loop_s);
  write_work(w, h.work);
  w.integer(h.implicit ? 1 : 0);
  if (h.implicit) {
    w.integer(h.implicit->solves);
    w.integer(h.implicit->iterations);
    w.integer(h.implicit->iterations_max);
    w.real(h.implicit->residual_max);
    w.real(h.implicit->tolerance);
  }
}

RunCheckpointHeader read_header(StateReader& r) {
  if (r.text() != magic) throw std::runtime_error("not a ghostflow checkpoint");
  if (r.integer() != format_version) throw std::runtime_error("checkpoint of another format version");
  RunCheckpointHeader h;
  h.nodes = r.integer();
  h.capsules = r.integer();
  h.grid = r.integer();
  h.step = long(r.integer());
  TimeStepChoice& ts = h.time_step;
  for (double* v : {&ts.dt, &ts.explicit_limit, &ts.accuracy_limit, &ts.solver_limit, &ts.inertia_limit}) *v = r.real();
  ts.automatic = r.integer() != 0;
  ts.explicit_limit_source = r.text();
  ts.limited_by = r.text();
  h.wall_s = r.real();
  h.loop_s = r.real();
  read_work(r, h.work);
  if (r.integer() != 0) {
    ImplicitSolveStats st;
    st.solves = long(r.integer());
    st.iterations = long(r.integer());
    st.iterations_max = int(r.integer());
    st.residual_max = r.real();
    st.tolerance = r.real();
    h.implicit = st;
  }
  return h;
}

}  // namespace ghostflow::sim
