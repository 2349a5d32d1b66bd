// One run, as a story: build the scene, release the capsule at t = 0 into the developed shear flow,
// step (forces -> spread -> fluid -> interpolate -> move), watch for blow-up, emit diagnostics.
#include "simulation.hpp"

#include "capsule_contact.hpp"
#include "companion_run.hpp"
#include "coupled_system.hpp"
#include "initial_mesh.hpp"
#include "integrator_traits.hpp"
#include "linear_theory.hpp"
#include "message_number.hpp"
#include "run_checkpoint.hpp"
#include "run_diagnostics.hpp"
#include "run_failures.hpp"
#include "run_warnings.hpp"
#include "stability_watch.hpp"
#include "time_step_choice.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <stdexcept>

namespace ghostflow::sim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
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
      ref.taylor_D_max_rel =
          std::max(ref.taylor_D_max_rel, std::abs(D[i] - ref.taylor_D[i]) / ref.taylor_D[i]);
  r.linear_theory = ref;
}

}  // namespace

RunSummary run_simulation(const Scene& job, ResultSink& sink, const Checkpoint* resume) {
  check_scene(job);
  const auto t_start = Clock::now();
  RunSummary r;
  // A resumed run reads its header first: its time step is the one the run started with.
  std::optional<StateReader> state;
  std::optional<RunCheckpointHeader> resumed;
  if (resume) {
    state.emplace(resume->state);
    resumed = read_header(*state);
  }
  // "dt": "auto" is resolved before anything uses the time step. A Stokes system does not, so the
  // estimate runs on the run's own system (its plans, no second solver); a Navier-Stokes solver is
  // built with dt, so with inertia the estimate gets a Stokes system of its own first.
  Scene sc = job;
  const bool resolve_before_system = job.time.dt_auto && job.flow.reynolds > 0 && !resumed;
  if (resumed) {
    r.time_step = resumed->time_step;
    sc.time.dt = r.time_step.dt;
  } else if (resolve_before_system) {
    r.time_step = resolve_time_step(job);
    sc.time.dt = r.time_step.dt;
  }
  const auto meshes = build_capsule_meshes(sc);
  const TriMesh mesh = concatenate(meshes);
  r.nodes = int(mesh.nodes.size());
  r.elements = int(mesh.tris.size());
  r.mesh_quality = mesh_quality(mesh);
  r.G = sc.capsule().membrane.G;
  r.Ca = sc.capsule().membrane.G / shear_modulus_in_law_units(sc.capsule().membrane);
  r.paper = paper_values_for(sc);

  if (resumed && (resumed->nodes != r.nodes || resumed->capsules != std::int64_t(meshes.size()) ||
                  resumed->grid != sc.domain.grid))
    throw std::runtime_error("the checkpoint belongs to another run (" + std::to_string(resumed->nodes) + " nodes, grid " +
                             std::to_string(resumed->grid) + ")");
  CoupledSystem sys(sc, meshes, r.work);
  if (!resolve_before_system && !resumed) {
    r.time_step = resolve_time_step(sc, sys, mesh.nodes);
    sc.time.dt = r.time_step.dt;
  }
  r.h = sys.grid().h;
  const double dt = sc.time.dt;
  const long steps = std::lround(sc.time.end / dt);
  Positions x = mesh.nodes;
  const MembraneForces& membranes = sys.membrane();
  const std::size_t capsules = membranes.capsule_count();
  std::vector<RunDiagnostics> diags;
  std::vector<StabilityWatch> watches;
  for (std::size_t c = 0, first = 0; c < capsules; first += meshes[c].nodes.size(), ++c) {
    diags.emplace_back(sc, c, membranes, x, steps, r.work);
    watches.emplace_back(x, membranes.capsule(c).triangles(), first, meshes[c].nodes.size(), sc.numerics.threads);
  }
  // How close the capsules' membranes come (to each other's and their own periodic images), and
  // whether one passes into another.
  std::vector<CapsuleNodes> capsule_nodes;
  for (std::size_t c = 0, first = 0; c < capsules; first += meshes[c].nodes.size(), ++c)
    capsule_nodes.push_back({first, meshes[c].nodes.size(), &membranes.capsule(c).triangles()});
  const CapsuleContact contact(std::move(capsule_nodes), sc.domain.box, sys.grid().h);
  ClosestApproach closest;
  ContactSchedule contact_schedule;
  RunSnapshots snapshots(sc, membranes, steps, r.work);
  const auto integrator = make_time_integrator(sc.numerics);
  if (linearly_implicit(sc.numerics.integrator))
    r.implicit = ImplicitSolveStats{.tolerance = sc.numerics.implicit_tolerance};
  for (auto& w : scene_warnings(sc)) r.warnings.push_back(std::move(w));
  // The positions at the start of the current step: the last state that passed every check, kept
  // for the snapshot of a failed run.
  Positions x_good = x;
  // Which capsule an alarm or a diagnosis is about, when there are several.
  const auto about = [&](std::size_t c) { return capsules > 1 ? "capsule " + std::to_string(c) + ": " : std::string(); };
  // Every capsule's diagnostics due at this step, their columns in one sample.
  const auto diagnose = [&](long step, double t) -> std::optional<Alarm> {
    Sample sample;
    sample.t = t;
    for (std::size_t c = 0; c < capsules; ++c)
      if (auto bad = diags[c].at_step(step, t, x, sample, sink)) return Alarm{about(c) + *bad, -1, int(c)};
    if (!sample.values.empty()) sink.on_sample(sample);
    snapshots.at_step(step, t, x, sink);
    return std::nullopt;
  };

  // The run's whole state at the end of step `done`, handed to the sink.
  const double wall_before = resumed ? resumed->wall_s : 0.0, loop_before = resumed ? resumed->loop_s : 0.0;
  auto t_loop = Clock::now();
  const auto checkpoint = [&](long done) {
    StateWriter w;
    write_header(w, {.nodes = r.nodes, .capsules = std::int64_t(capsules), .grid = sc.domain.grid, .step = done,
                     .time_step = r.time_step, .wall_s = wall_before + seconds_since(t_start),
                     .loop_s = loop_before + seconds_since(t_loop), .work = r.work, .implicit = r.implicit});
    w.positions(x);
    for (std::size_t c = 0; c < capsules; ++c) {
      diags[c].save(w);
      watches[c].save(w);
    }
    closest.save(w);
    contact_schedule.save(w);
    sys.save_state(w);
    integrator->save_state(w);
    sink.on_checkpoint(Checkpoint{done, double(done) * dt, w.bytes()});
  };

  // Every run that fails at step time t keeps the state it started that step from, so a user can
  // see where it broke, and says what its membranes had become by then.
  const auto keep_last_good_state = [&](double t) {
    snapshots.write(t - dt, x_good, sink, "last good state before the failure");
    r.error_message += " Its last good state (gamma_dot t = " + message_number(t - dt) + ") is saved as a VTK snapshot.";
    assess_membranes(r, sc, membranes, meshes, x_good);
  };

  long first_step = 1;
  if (resumed) {
    Positions saved = state->positions();
    if (saved.size() != x.size()) throw std::runtime_error("checkpoint state: node count differs");
    x = std::move(saved);
    x_good = x;
    for (std::size_t c = 0; c < capsules; ++c) {
      diags[c].load(*state);
      watches[c].load(*state);
    }
    closest.load(*state);
    contact_schedule.load(*state);
    sys.load_state(*state);
    integrator->load_state(*state);
    state->expect_end();
    const long fluid_bytes = r.work.fluid_bytes, plane_force_bytes = r.work.plane_force_bytes;
    r.work = resumed->work;
    r.work.fluid_bytes = fluid_bytes;
    r.work.plane_force_bytes = plane_force_bytes;
    if (r.implicit && resumed->implicit) r.implicit = resumed->implicit;
    r.resumed_from = Checkpoint{resumed->step, double(resumed->step) * dt, {}};
    first_step = resumed->step + 1;
    r.steps = resumed->step;
    r.final_t = double(resumed->step) * dt;
  } else {
    diagnose(0, 0.0);  // a resumed run sent its t = 0 diagnostics before it stopped
  }
  t_loop = Clock::now();
  long step = 0;
  for (step = first_step; step <= steps; ++step) {
    if (sink.cancel_requested()) {
      if (sink.checkpoint_due(true)) checkpoint(step - 1);
      r.status = RunSummary::Status::cancelled;
      r.error_code = "cancelled";
      r.error_message = "cancelled at step " + std::to_string(step - 1);
      break;
    }
    const double t = step * dt;
    // Capsule 0's watch looks at every node's velocity; each watch at its own capsule's shape.
    std::optional<Alarm> alarm = watches[0].check_velocity(integrator->begin_step(sys, x));
    if (!alarm) {
      x_good = x;
      integrator->end_step(sys, x, dt);
      if (const auto solve = integrator->last_solve()) {
        record_solve(*r.implicit, *solve);
        if (!solve->converged) {
          fail_solve(r, sc, step, t, *solve);
          keep_last_good_state(t);
          break;
        }
      }
      for (std::size_t c = 0; c < capsules && !alarm; ++c)
        if ((alarm = watches[c].check_positions(x, membranes.capsule(c).area_ratio(), step))) {
          alarm->reason = about(c) + alarm->reason;
          alarm->capsule = int(c);
        }
    }
    if (!alarm && contact_schedule.due(largest_displacement(x, x_good))) {
      const ContactMeasure m = contact.measure(x);
      contact_schedule.measured(m.gap, r.h);
      closest.update(m, t);
      if (m.interpenetrated()) {
        fail_interpenetration(r, sc, r.h, step, t, m);
        keep_last_good_state(t);
        break;
      }
    }
    if (!alarm) alarm = diagnose(step, t);
    if (alarm) {
      fail_unstable(r, sc, sys, mesh, step, t, *alarm);
      keep_last_good_state(t);
      break;
    }
    r.steps = step;
    r.final_t = t;
    sink.on_progress(Progress{step, steps, t, wall_before + seconds_since(t_start)});
    if (step < steps && sink.checkpoint_due(false)) checkpoint(step);
  }

  const double loop_s = loop_before + seconds_since(t_loop);
  r.step_ms = r.steps > 0 ? 1e3 * loop_s / double(r.steps) : 0.0;
  if (r.status == RunSummary::Status::succeeded) {
    for (std::size_t c = 0; c < capsules; ++c) {
      CapsuleOutcome out;
      out.motion = diags[c].motion();
      // Eqs 35-37 assume a steady shape: a tumbling capsule gets no period (the result says why).
      if (sc.outputs.tank_treading && !(out.motion && out.motion->tumbling())) {
        out.tank_treading = diags[c].tank_treading(x, dt);
        ++r.work.tank_treading;
      }
      r.capsules.push_back(out);
    }
    r.motion = r.capsules[0].motion;
    r.tank_treading = r.capsules[0].tank_treading;
    attach_linear_theory(r, sc, diags[0]);
    assess_membranes(r, sc, membranes, meshes, x);
  }
  if (r.error_code != "capsules_interpenetrated") assess_contact(r, closest, r.h);
  r.wall_s = wall_before + seconds_since(t_start);
  return r;
}

RunSummary run_simulation_reporting_errors(const Scene& scene, ResultSink& sink, const Checkpoint* resume) noexcept {
  try {
    return run_with_companion(scene, sink, resume);
  } catch (const std::bad_alloc&) {
    // Under the job process's address-space limit this is the run outgrowing its estimate.
    RunSummary r;
    r.status = RunSummary::Status::failed;
    r.error_code = "out_of_memory";
    r.error_message = "the run could not allocate the memory it needed (the job process's address-space limit, or "
                      "the machine's memory): make the job smaller (grid, mesh, outputs) or raise --job-memory-limit";
    return r;
  } catch (const std::exception& e) {
    RunSummary r;
    r.status = RunSummary::Status::failed;
    r.error_code = "internal_error";
    r.error_message = e.what();
    return r;
  }
}

}  // namespace ghostflow::sim
