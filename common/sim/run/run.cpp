#include "sim/run/run.hpp"

#include "sim/membrane/initial_mesh.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/reference/linear_theory.hpp"
#include "sim/run/message_number.hpp"
#include "sim/reference/paper_reference.hpp"
#include "sim/run/run_failures.hpp"
#include "sim/run/run_warnings.hpp"
#include "sim/time/time_step_choice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ghostflow::sim {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void check_scene(const Scene& sc) {
  if (sc.flow.reynolds > 0 && sc.flow.driver == Driver::imposed)
    throw std::invalid_argument("the imposed shear driver is Stokes-only (reynolds must be 0)");
  if (sc.flow.reynolds > 0 && integrator_traits(sc.numerics.integrator).stokes_only)
    throw std::invalid_argument(std::string(integrator_traits(sc.numerics.integrator).name) + " is Stokes-only");
  if (sc.domain.grid < 8 || sc.domain.grid % 2) throw std::invalid_argument("grid must be even, >= 8");
  if (!(sc.time.dt > 0) || !(sc.time.end > 0)) throw std::invalid_argument("dt and end must be > 0");
}

void record_solve(ImplicitSolveStats& st, const LinearSolveReport& solve) {
  st.solves += solve.solves;
  st.iterations += solve.iterations;
  st.iterations_max = std::max(st.iterations_max, solve.iterations);
  st.residual_max = std::max(st.residual_max, solve.residual);
}

double largest_displacement(const Positions& x, const Positions& before) {
  double d2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) d2 = std::max(d2, (x[i] - before[i]).squaredNorm());
  return std::sqrt(d2);
}

void attach_linear_theory(RunSummary& r, const Scene& sc, const RunDiagnostics& diag) {
  if (sc.outputs.reference != Reference::linear_theory || diag.sample_times().empty()) return;
  LinearTheoryReference ref;
  ref.t = diag.sample_times();
  ref.taylor_D = LinearTheory(StrainEnergy::from_spec(sc.capsule().membrane)).taylor_D(ref.t);
  const auto& D = diag.sample_taylor();
  const double d_end = ref.taylor_D.back();
  ref.taylor_D_final_rel = std::abs(D.back() - d_end) / d_end;
  for (std::size_t i = 0; i < ref.t.size(); ++i)
    if (ref.taylor_D[i] >= 0.25 * d_end)
      ref.taylor_D_max_rel = std::max(ref.taylor_D_max_rel, std::abs(D[i] - ref.taylor_D[i]) / ref.taylor_D[i]);
  r.linear_theory = ref;
}

// A part of the run's state, written to a checkpoint and read back from it.
template <class Part>
void save_part(const Part& p, StateWriter& w) { p.save(w); }
void save_part(const CoupledSystem& s, StateWriter& w) { s.save_state(w); }
void save_part(const TimeIntegrator& i, StateWriter& w) { i.save_state(w); }
template <class Part>
void load_part(Part& p, StateReader& r) { p.load(r); }
void load_part(CoupledSystem& s, StateReader& r) { s.load_state(r); }
void load_part(TimeIntegrator& i, StateReader& r) { i.load_state(r); }

}  // namespace

Run::Run(const Scene& job, ResultSink& sink, const Checkpoint* resume) : sink_(sink), sc_(job) {
  check_scene(job);
  // A resumed run reads its header first: its time step is the one the run started with.
  if (resume) {
    state_.emplace(resume->state);
    resumed_ = read_header(*state_);
  }
  // "dt": "auto" is resolved before anything uses the time step. A Stokes system does not, so the
  // estimate runs on the run's own system (its plans, no second solver); a Navier-Stokes solver is
  // built with dt, so with inertia the estimate gets a Stokes system of its own first.
  const bool resolve_before_system = job.time.dt_auto && job.flow.reynolds > 0 && !resumed_;
  if (resumed_) {
    r_.time_step = resumed_->time_step;
    sc_.time.dt = r_.time_step.dt;
  } else if (resolve_before_system) {
    r_.time_step = resolve_time_step(job);
    sc_.time.dt = r_.time_step.dt;
  }
  meshes_ = build_capsule_meshes(sc_);
  mesh_ = concatenate(meshes_);
  r_.nodes = int(mesh_.nodes.size());
  r_.elements = int(mesh_.tris.size());
  r_.mesh_quality = mesh_quality(mesh_);
  r_.G = sc_.capsule().membrane.G;
  r_.Ca = sc_.capsule().membrane.G / shear_modulus_in_law_units(sc_.capsule().membrane);
  r_.paper = paper_values_for(sc_);
  if (resumed_ && (resumed_->nodes != r_.nodes || resumed_->capsules != std::int64_t(meshes_.size()) ||
                   resumed_->grid != sc_.domain.grid))
    throw std::runtime_error("the checkpoint belongs to another run (" + std::to_string(resumed_->nodes) +
                             " nodes, grid " + std::to_string(resumed_->grid) + ")");
  sys_.emplace(sc_, meshes_, r_.work);
  if (!resolve_before_system && !resumed_) resolve_time_step_with_system();
  r_.h = sys_->grid().h;
  steps_ = std::lround(sc_.time.end / sc_.time.dt);
  x_ = mesh_.nodes;
  set_up_watches();
  snapshots_.emplace(sc_, sys_->membrane(), steps_, r_.work);
  integrator_ = make_time_integrator(sc_.numerics);
  if (linearly_implicit(sc_.numerics.integrator)) r_.implicit = ImplicitSolveStats{.tolerance = sc_.numerics.implicit_tolerance};
  for (auto& w : scene_warnings(sc_)) r_.warnings.push_back(std::move(w));
  x_good_ = x_;
  if (resumed_) {
    wall_before_ = resumed_->wall_s;
    loop_before_ = resumed_->loop_s;
  }
  t_loop_ = Clock::now();
  if (resumed_) restore();
  else diagnose(0, 0.0);  // a resumed run sent its t = 0 diagnostics before it stopped
  t_loop_ = Clock::now();
}

void Run::resolve_time_step_with_system() {
  r_.time_step = resolve_time_step(sc_, *sys_, mesh_.nodes);
  sc_.time.dt = r_.time_step.dt;
}

void Run::set_up_watches() {
  const MembraneForces& membranes = sys_->membrane();
  // Each capsule's diagnostics and stability watch; how close the capsules' membranes come (to
  // each other's and their own periodic images), and whether one passes into another.
  std::vector<CapsuleNodes> capsule_nodes;
  for (std::size_t c = 0, first = 0; c < membranes.capsule_count(); first += meshes_[c].nodes.size(), ++c) {
    diags_.emplace_back(sc_, c, membranes, x_, steps_, r_.work);
    watches_.emplace_back(x_, membranes.capsule(c).triangles(), first, meshes_[c].nodes.size(), sc_.numerics.threads);
  }
  for (std::size_t c = 0, first = 0; c < membranes.capsule_count(); first += meshes_[c].nodes.size(), ++c)
    capsule_nodes.push_back({first, meshes_[c].nodes.size(), &membranes.capsule(c).triangles()});
  contact_.emplace(std::move(capsule_nodes), sc_.domain.box, sys_->grid().h);
}

template <class F>
void Run::each_part(F&& f) {
  for (std::size_t c = 0; c < diags_.size(); ++c) {
    f(diags_[c]);
    f(watches_[c]);
  }
  f(closest_);
  f(contact_schedule_);
  f(*sys_);
  f(*integrator_);
}

void Run::checkpoint(long done) {
  StateWriter w;
  write_header(w, {.nodes = r_.nodes, .capsules = std::int64_t(diags_.size()), .grid = sc_.domain.grid, .step = done,
                   .time_step = r_.time_step, .wall_s = wall_before_ + seconds_since(t_start_),
                   .loop_s = loop_before_ + seconds_since(t_loop_), .work = r_.work, .implicit = r_.implicit});
  w.positions(x_);
  each_part([&](const auto& part) { save_part(part, w); });
  sink_.on_checkpoint(Checkpoint{done, double(done) * sc_.time.dt, w.bytes()});
}

void Run::restore() {
  StateReader& state = *state_;
  Positions saved = state.positions();
  if (saved.size() != x_.size()) throw std::runtime_error("checkpoint state: node count differs");
  x_ = std::move(saved);
  x_good_ = x_;
  each_part([&](auto& part) { load_part(part, state); });
  state.expect_end();
  const long fluid_bytes = r_.work.fluid_bytes, plane_force_bytes = r_.work.plane_force_bytes;
  r_.work = resumed_->work;
  r_.work.fluid_bytes = fluid_bytes;
  r_.work.plane_force_bytes = plane_force_bytes;
  if (r_.implicit && resumed_->implicit) r_.implicit = resumed_->implicit;
  r_.resumed_from = Checkpoint{resumed_->step, double(resumed_->step) * sc_.time.dt, {}};
  step_ = resumed_->step;
  r_.steps = resumed_->step;
  r_.final_t = double(resumed_->step) * sc_.time.dt;
}

std::string Run::about(std::size_t capsule) const {
  return diags_.size() > 1 ? "capsule " + std::to_string(capsule) + ": " : std::string();
}

std::optional<Alarm> Run::diagnose(long step, double t) {
  Sample sample;
  sample.t = t;
  for (std::size_t c = 0; c < diags_.size(); ++c)
    if (auto bad = diags_[c].at_step(step, t, x_, sample, sink_)) return Alarm{about(c) + *bad, -1, int(c)};
  if (!sample.values.empty()) sink_.on_sample(sample);
  snapshots_->at_step(step, t, x_, sink_);
  return std::nullopt;
}

void Run::keep_last_good_state(double t) {
  const double dt = sc_.time.dt;
  snapshots_->write(t - dt, x_good_, sink_, "last good state before the failure");
  r_.error_message += " Its last good state (gamma_dot t = " + message_number(t - dt) + ") is saved as a VTK snapshot.";
  assess_membranes(r_, sc_, sys_->membrane(), meshes_, x_good_);
}

std::optional<Alarm> Run::watch_step(long step, double) {
  // Each watch at its own capsule's shape, after the move.
  for (std::size_t c = 0; c < watches_.size(); ++c)
    if (auto alarm = watches_[c].check_positions(x_, sys_->membrane().capsule(c).area_ratio(), step)) {
      alarm->reason = about(c) + alarm->reason;
      alarm->capsule = int(c);
      return alarm;
    }
  return std::nullopt;
}

bool Run::watch_contact(long step, double t) {
  if (!contact_schedule_.due(largest_displacement(x_, x_good_))) return true;
  const ContactMeasure m = contact_->measure(x_);
  contact_schedule_.measured(m.gap, r_.h);
  closest_.update(m, t);
  if (!m.interpenetrated()) return true;
  fail_interpenetration(r_, sc_, r_.h, step, t, m);
  keep_last_good_state(t);
  return false;
}

bool Run::step() {
  if (ended_ || step_ >= steps_) return false;
  const long step = step_ + 1;
  const double dt = sc_.time.dt;
  if (sink_.cancel_requested()) {
    if (sink_.checkpoint_due(true)) checkpoint(step - 1);
    r_.status = RunSummary::Status::cancelled;
    r_.error_code = "cancelled";
    r_.error_message = "cancelled at step " + std::to_string(step - 1);
    ended_ = true;
    return false;
  }
  const double t = double(step) * dt;
  // Capsule 0's watch looks at every node's velocity, before anything moves.
  std::optional<Alarm> alarm = watches_[0].check_velocity(integrator_->begin_step(*sys_, x_));
  if (!alarm) {
    x_good_ = x_;
    integrator_->end_step(*sys_, x_, dt);
    if (const auto solve = integrator_->last_solve()) {
      record_solve(*r_.implicit, *solve);
      if (!solve->converged) {
        fail_solve(r_, sc_, step, t, *solve);
        keep_last_good_state(t);
        ended_ = true;
        return false;
      }
    }
    alarm = watch_step(step, t);
  }
  if (!alarm && !watch_contact(step, t)) {
    ended_ = true;
    return false;
  }
  if (!alarm) alarm = diagnose(step, t);
  if (alarm) {
    fail_unstable(r_, sc_, *sys_, mesh_, step, t, *alarm);
    keep_last_good_state(t);
    ended_ = true;
    return false;
  }
  step_ = step;
  r_.steps = step;
  r_.final_t = t;
  sink_.on_progress(Progress{step, steps_, t, wall_before_ + seconds_since(t_start_)});
  if (step < steps_ && sink_.checkpoint_due(false)) checkpoint(step);
  return step < steps_;
}

RunSummary Run::finish() {
  const double loop_s = loop_before_ + seconds_since(t_loop_);
  r_.step_ms = r_.steps > 0 ? 1e3 * loop_s / double(r_.steps) : 0.0;
  if (r_.status == RunSummary::Status::succeeded) {
    for (auto& diag : diags_) {
      CapsuleOutcome out;
      out.motion = diag.motion();
      // Eqs 35-37 assume a steady shape: a tumbling capsule gets no period (the result says why).
      if (sc_.outputs.tank_treading && !(out.motion && out.motion->tumbling())) {
        out.tank_treading = diag.tank_treading(x_, sc_.time.dt);
        ++r_.work.tank_treading;
      }
      r_.capsules.push_back(out);
    }
    r_.motion = r_.capsules[0].motion;
    r_.tank_treading = r_.capsules[0].tank_treading;
    attach_linear_theory(r_, sc_, diags_[0]);
    assess_membranes(r_, sc_, sys_->membrane(), meshes_, x_);
  }
  if (r_.error_code != "capsules_interpenetrated") assess_contact(r_, closest_, r_.h);
  r_.wall_s = wall_before_ + seconds_since(t_start_);
  return std::move(r_);
}

}  // namespace ghostflow::sim
