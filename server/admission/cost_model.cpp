#include "admission/cost_model.hpp"

#include "sim/time/integrator_traits.hpp"
#include "sim/run/companion_run.hpp"
#include "sim/fluid/fluid_solver.hpp"
#include "sim/diagnostics/observables.hpp"
#include "sim/time/stable_dt_estimate.hpp"
#include "sim/time/time_step_choice.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::server {

namespace {

// Navier-Stokes transforms the advection products as well as the forces: about 4x the FFTs.
constexpr double navier_stokes_fluid_factor = 4.0;
// Parallel efficiency: t(threads) = t(1) / threads^0.7 (the fluid solve is memory bound).
constexpr double thread_exponent = 0.7;
// FFTW planning, in units of one fluid solve: MEASURE and PATIENT time many candidate plans, each
// for at least a minimum time, which puts a floor under small grids: without wisdom a solver's
// MEASURE planning took 0.25, 0.18, 0.50, 0.51 and 2.24 s at 24, 32, 48, 64 and 128^3 here
// (2026-12-17), which 0.2 s + 40 solves meets within a factor 1.7 (0.21, 0.21, 0.29, 0.42 and
// 2.25 s with the built-in constants). With the grid's plans in wisdom the planner only reads
// them: the whole setup of a 64^3 job fell from 0.50 to 0.03 s, of a 128^3 one from 2.24 to
// 0.14 s, about one solve (priced as ESTIMATE's).
constexpr double planning_solves_estimate = 1, planning_solves_measure = 40, planning_solves_patient = 400;
constexpr double planning_floor_measured_s = 0.2;
// Membrane state per node (positions, velocities, forces, reference geometry, kernel stencils)
// and per element (reference shape, law state, and the 176-byte linearisation the force derivative
// keeps for the implicit steps and dt auto's power iteration), rounded up from the structures in
// common/sim.
constexpr long long bytes_per_node = 1024, bytes_per_element = 448;
constexpr long long double_bytes = sizeof(double);
// Outputs held until the end of the run: a sample column costs ~120 bytes in memory (a map entry
// of the engine's sample, and its text in the result JSON); a histogram bin or a profile point
// ~50; a VTK snapshot ~120 bytes per node while it is written.
constexpr long long bytes_per_sample_value = 120, bytes_per_bin = 50, bytes_per_profile_point = 50;
constexpr long long bytes_per_snapshot_node = 120;
// A stable run keeps E/E0 within (0.02, 50) (the stability watch), so a histogram has at most
// 50/bin_width bins; a profile about as many points as the membrane has elements along its section.
constexpr double max_strain_range = 50;

long long output_bytes(const sim::Scene& sc, long long nodes) {
  const double samples = std::floor(sc.time.end / sc.outputs.every) + 2;
  std::size_t columns = 0;
  for (std::size_t c = 0; c < sc.capsules.size(); ++c) columns += sim::series_columns(sc, c).size();
  double bytes = samples * double(columns + 1) * bytes_per_sample_value;
  const double capsules = double(sc.capsules.size());
  bytes += capsules * double(sc.outputs.histogram_times.size()) * std::min(1e6, max_strain_range / sc.outputs.histogram_bin_width) *
           bytes_per_bin;
  bytes += capsules * double(sc.outputs.profile_times.size()) * 4.0 * std::sqrt(double(nodes)) * bytes_per_profile_point;
  if (!sc.outputs.snapshot_times.empty()) bytes += double(nodes) * bytes_per_snapshot_node;
  return (long long)bytes;
}

// On disk: a sample value ~30 bytes as a row's JSON and ~20 in the result's series; a histogram
// bin or profile point ~20 bytes of text, twice (rows and result); a legacy VTK snapshot ~120
// bytes a node (positions, triangles, the point fields); a checkpoint the membrane's state and,
// for Navier-Stokes, the fluid's velocity (two fields of 3 doubles a cell).
constexpr double stored_bytes_per_sample_value = 50, stored_bytes_per_point = 40;
constexpr long long stored_bytes_per_node = 120, checkpoint_bytes_per_node = 96;

long long stored_bytes(const sim::Scene& sc, long long nodes, long long& snapshot_file) {
  const double samples = std::floor(sc.time.end / sc.outputs.every) + 2;
  std::size_t columns = 0;
  for (std::size_t c = 0; c < sc.capsules.size(); ++c) columns += sim::series_columns(sc, c).size();
  double bytes = samples * double(columns + 1) * stored_bytes_per_sample_value;
  const double capsules = double(sc.capsules.size());
  bytes += capsules * double(sc.outputs.histogram_times.size()) *
           std::min(1e6, max_strain_range / sc.outputs.histogram_bin_width) * stored_bytes_per_point;
  bytes += capsules * double(sc.outputs.profile_times.size()) * 4.0 * std::sqrt(double(nodes)) * stored_bytes_per_point;
  snapshot_file = nodes * stored_bytes_per_node;
  bytes += double(sc.outputs.snapshot_times.size()) * double(snapshot_file);
  bytes += double(nodes) * checkpoint_bytes_per_node;
  if (sc.flow.reynolds > 0) bytes += 2.0 * 3.0 * std::pow(double(sc.domain.grid), 3) * double(double_bytes);
  return (long long)bytes;
}

// Operator products (each about one velocity evaluation) a solve of an implicit step takes, the
// first guess's own included. They grow with how far the solve's coefficient c (dt, or gamma dt
// for ros2's matrix) is past the explicit limit; measured with the extrapolated first guess
// (docs/results.md#stiff-membranes-semi_implicit-and-ros2): 1.7 a solve at 0.8 times the limit, 7.6 at 10x, 12 at 15x, 16-29
// at 600-800x and 32 at 1,500x (semi_implicit), 30 at 52x (ros2). 1 + 4 ln(1 + c / limit), the
// limit by the admission's rule of thumb, is within a factor 2 of every one of them.
double implicit_products_per_solve(const sim::Scene& sc) {
  const double limit = sim::rule_of_thumb_explicit_limit(sc);
  const double gamma = sim::integrator_traits(sc.numerics.integrator).solve_shift;
  if (!(limit > 0) || !std::isfinite(limit)) return 1.0;
  const double products = 1 + 4 * std::log1p(gamma * sc.time.dt / limit);
  return std::min(products, double(std::max(1, sc.numerics.implicit_max_iterations)));
}

double planning_solves(sim::FftPlanning p) {
  switch (p) {
    case sim::FftPlanning::estimate: return planning_solves_estimate;
    case sim::FftPlanning::measure: return planning_solves_measure;
    case sim::FftPlanning::patient: return planning_solves_patient;
  }
  return planning_solves_measure;
}

// The planning of the solver's transforms: reading wisdom, or planning afresh.
double planning_s(sim::FftPlanning p, double fluid_s, bool known) {
  if (known || p == sim::FftPlanning::estimate) return planning_solves_estimate * fluid_s;
  return planning_floor_measured_s + planning_solves(p) * fluid_s;
}

}  // namespace

long long estimate_memory(const sim::Scene& scene) { return estimate_cost(scene).memory_bytes; }

CostEstimate estimate_cost(const sim::Scene& sc, const CostConstants& k, const KnownFftPlans& known) {
  CostEstimate c;
  c.constants = k;
  const double fluid_s_per_unit = k.fluid_s_per_unit, node_s = k.node_s;
  const long long N = sc.domain.grid;
  c.steps = std::lround(sc.time.end / sc.time.dt);
  for (const auto& capsule : sc.capsules) {
    const long n = capsule.mesh.n;
    c.nodes += 6 * n * n + 2;  // cubed sphere
    c.elements += 12 * n * n;
  }

  // The solver's own count of its grid fields (common/sim/fluid/fluid_solver.hpp).
  const bool navier_stokes = sc.flow.reynolds > 0;
  c.fluid_bytes = sim::fluid_solver_bytes(sim::PeriodicGrid(int(N), sc.domain.box), navier_stokes);
  if (sc.flow.driver == sim::Driver::force_planes) c.fluid_bytes += N * double_bytes;
  c.mesh_bytes = c.nodes * bytes_per_node + c.elements * bytes_per_element;
  // The implicit steps' GMRES keeps a Krylov basis of up to 100 vectors (and two more) of 3 doubles
  // a node (sim/stiff_solve.cpp).
  if (sim::linearly_implicit(sc.numerics.integrator))
    c.mesh_bytes += (std::min(sc.numerics.implicit_max_iterations, 100) + 2) * 3 * double_bytes * c.nodes;
  c.output_bytes = output_bytes(sc, c.nodes);
  c.memory_bytes = c.fluid_bytes + c.mesh_bytes + c.output_bytes;
  c.stored_bytes = stored_bytes(sc, c.nodes, c.snapshot_file_bytes);

  const double speedup = std::pow(double(std::max(1, sc.numerics.threads)), thread_exponent);
  const double fluid_s =
      fluid_s_per_unit * double(N * N * N) * std::log2(double(N)) * (navier_stokes ? navier_stokes_fluid_factor : 1.0);
  // Velocity evaluations a step; each operator product of an implicit step's solve costs about one.
  const sim::IntegratorTraits& integrator = sim::integrator_traits(sc.numerics.integrator);
  const double solves_per_step =
      double(integrator.evaluations) * (integrator.linearly_implicit ? 1.0 + implicit_products_per_solve(sc) : 1.0);
  c.step_s = solves_per_step * (fluid_s + node_s * c.nodes) / speedup;
  c.fft_plans_known = known && known(sc);
  c.setup_s = planning_s(sc.numerics.planning, fluid_s, c.fft_plans_known) + 10 * node_s * c.nodes;
  // dt auto measures the explicit limit first: a power iteration of up to 60 linearised velocity
  // evaluations through the run's own chain (sim/stable_dt_estimate.hpp), each about one solve
  // (0.15 s of a 48^3 job's 0.5 s setup, measured 2026-12-17).
  if (sc.time.dt_auto) c.setup_s += sim::stable_dt_max_iterations * (fluid_s + node_s * c.nodes) / speedup;
  c.run_time_s = c.setup_s + double(c.steps) * c.step_s;
  // The companion runs after the job, so it adds time but not memory (its grid or mesh is coarser,
  // or it is the same job at half the step: no more than the job itself holds).
  if (const auto sibling = sim::companion_sibling(sc)) {
    c.companion_s = estimate_cost(sibling->scene, k, known).run_time_s;
    c.run_time_s += c.companion_s;
  }
  return c;
}

nlohmann::json to_json(const CostEstimate& c) {
  nlohmann::json j = {{"steps", c.steps},
          {"nodes", c.nodes},
          {"elements", c.elements},
          {"memory_bytes", c.memory_bytes},
          {"fluid_bytes", c.fluid_bytes},
          {"mesh_bytes", c.mesh_bytes},
          {"output_bytes", c.output_bytes},
          {"stored_bytes", c.stored_bytes},
          {"step_s", c.step_s},
          {"setup_s", c.setup_s},
          {"fft_plans_known", c.fft_plans_known},
          {"run_time_s", c.run_time_s},
          {"model", "step_s = (fluid N^3 log2 N [x4 if reynolds > 0] + node * nodes) [x2 for rk2; x(1 + p) for "
                    "semi_implicit and x2(1 + p) for ros2, p = 1 + 4 ln(1 + c/limit) GMRES products a solve, c = dt "
                    "(ros2: 1.71 dt), limit the explicit one by the rule of thumb] / threads^0.7; expect +-50 % "
                    "(explicit steps), a factor 2-3 either way (implicit steps: the iterations depend on the stiffness); "
                    "setup_s = FFTW planning (0.2 s + 40 solves for measure, 0.2 s + 400 for patient; one solve for "
                    "estimate or when this daemon's wisdom holds the grid's plans, fft_plans_known) + 10 node * nodes "
                    "[+ " + std::to_string(sim::stable_dt_max_iterations) + " evaluations for dt auto's power iteration]"},
          {"constants", {{"fluid_s_per_unit", c.constants.fluid_s_per_unit},
                         {"node_s", c.constants.node_s},
                         {"source", c.constants.source}}}};
  if (c.companion_s > 0) j["companion_s"] = c.companion_s;  // the companion's part of run_time_s
  return j;
}

}  // namespace ghostflow::server
