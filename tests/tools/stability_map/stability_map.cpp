#include "stability_map.hpp"

#include "sim/run/simulation.hpp"
#include "sim/time/time_step_choice.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace ghostflow::validation {

namespace {

const char* shape_name(sim::ShapeType s) {
  switch (s) {
    case sim::ShapeType::sphere: return "sphere";
    case sim::ShapeType::spheroid: return "oblate 2:1";
    case sim::ShapeType::biconcave: return "biconcave";
  }
  return "?";
}

const char* integrator_name(sim::Integrator i) {
  switch (i) {
    case sim::Integrator::euler: return "euler";
    case sim::Integrator::rk2: return "rk2";
    case sim::Integrator::semi_implicit: return "semi_implicit";
    case sim::Integrator::ros2: return "ros2";
  }
  return "?";
}

std::string number(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace

std::vector<MapCell> stability_map_cells(double reynolds) {
  std::vector<MapCell> cells;
  for (const auto shape : {sim::ShapeType::sphere, sim::ShapeType::spheroid, sim::ShapeType::biconcave})
    for (const double beta : {10.0, 100.0, 1e3, 1e4, 8.3e4})
      for (const double G : {0.005, 0.03, 0.3, 1.0})
        for (const auto integrator : {sim::Integrator::euler, sim::Integrator::rk2, sim::Integrator::semi_implicit,
                                      sim::Integrator::ros2})
          cells.push_back({shape, beta, G, integrator, reynolds});
  return cells;
}

sim::Scene cell_scene(const MapCell& cell, double end) {
  sim::Scene sc;
  sc.name = "stability_map";
  auto& c = sc.capsule();
  c.shape.type = cell.shape;
  if (cell.shape != sim::ShapeType::sphere) {
    c.shape.aspect = 0.5;
    c.shape.tilt_deg = 45;
    c.shape.reference_radius = sim::ReferenceRadius::equal_area;
  }
  c.mesh.n = 18;
  c.membrane.law = sim::LawType::evans_skalak;
  c.membrane.beta = cell.beta;
  c.membrane.G = cell.G;
  sc.domain = sim::DomainSpec{4.0, 32};
  sc.flow.reynolds = cell.reynolds;
  sc.numerics.integrator = cell.integrator;
  sc.numerics.planning = sim::FftPlanning::estimate;
  sc.time.dt_auto = true;
  sc.time.end = end;
  sc.outputs.every = 0.01;
  sc.outputs.series = {sim::Observable::taylor, sim::Observable::area, sim::Observable::volume};
  return sc;
}

CellOutcome run_cell(const MapCell& cell, double end, long max_steps, int threads) {
  sim::Scene sc = cell_scene(cell, end);
  sc.numerics.threads = threads;
  CellOutcome out;
  // The spec layer's rule (common/spec/job_spec.cpp): with inertia only euler steps; rk2 would
  // evaluate the velocity twice a step, the implicit steps linearise a Stokes velocity.
  if (cell.reynolds > 0 && cell.integrator != sim::Integrator::euler) {
    out.status = "refused";
    out.code = "incompatible_fields";
    out.message = std::string(integrator_name(cell.integrator)) + " with reynolds > 0";
    return out;
  }
  // What the service does first: the admission's prediction against its step limit.
  const sim::TimeStepChoice predicted = sim::predict_time_step(sc);
  const long predicted_steps = std::lround(std::ceil(end / predicted.dt));
  if (predicted_steps > max_steps) {
    out.status = "refused";
    out.code = "too_many_steps";
    out.dt = predicted.dt;
    out.dt_limited_by = predicted.limited_by;
    out.steps = predicted_steps;
    out.message = "auto dt " + number(predicted.dt) + " (" + predicted.limited_by + ") needs " +
                  std::to_string(predicted_steps) + " steps";
    return out;
  }
  sim::MemorySink sink;
  const sim::RunSummary r = sim::run_simulation_reporting_errors(sc, sink);
  out.status = r.status == sim::RunSummary::Status::succeeded ? "succeeded" : "failed";
  out.code = r.error_code;
  out.message = r.error_message;
  out.dt = r.time_step.dt;
  out.dt_limited_by = r.time_step.limited_by;
  out.steps = r.steps;
  out.t_reached = r.final_t;
  out.wall_s = r.wall_s;
  if (r.implicit) out.gmres_mean = r.implicit->iterations_mean();
  for (const auto& w : r.warnings) out.warnings.push_back(w.code);
  for (const auto& s : sink.samples)
    for (const auto& [k, v] : s.values) out.finite = out.finite && std::isfinite(v);
  if (!sink.samples.empty()) {
    const auto& last = sink.samples.back().values;
    if (last.count("taylor_D")) out.taylor_D = last.at("taylor_D");
    if (last.count("area_ratio")) out.area_change = last.at("area_ratio") - 1;
  }
  return out;
}

std::string markdown_header() {
  return "| shape | β | G | Re | integrator | dt (limited by) | outcome | D | area change | GMRES/solve | wall |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string markdown_row(const MapCell& cell, const CellOutcome& out) {
  std::ostringstream s;
  s << "| " << shape_name(cell.shape) << " | " << number(cell.beta, 2) << " | " << number(cell.G) << " | "
    << number(cell.reynolds) << " | " << integrator_name(cell.integrator) << " | "
    << (out.dt > 0 ? number(out.dt) + " (" + out.dt_limited_by + ")" : std::string("–")) << " | ";
  if (out.status == "succeeded") {
    s << "ok";
    for (const auto& w : out.warnings) s << ", " << w;
    s << " | " << number(out.taylor_D, 4) << " | " << number(out.area_change, 2) << " | ";
  } else if (out.status == "refused" && out.code == "too_many_steps") {
    s << "refused: " << out.steps << " steps | | | ";
  } else if (out.status == "refused") {
    s << "refused: " << out.code << " | | | ";
  } else {
    s << out.code << " at γ̇t " << number(out.t_reached + out.dt) << " | | | ";
  }
  s << (out.gmres_mean > 0 ? number(out.gmres_mean) : std::string("–")) << " | "
    << (out.status == "refused" ? std::string("–") : number(out.wall_s, 2) + " s") << " |\n";
  return s.str();
}

}  // namespace ghostflow::validation
