#pragma once
// The stability map: shape x beta x G x integrator on 32^3, each cell run to a stated gd*t with
// dt "auto" and reported as what the service would report: succeeded (with its dt, D and area
// change and any warnings), failed with its diagnosis, or refused because the auto step would
// need more steps than the map allows (what --max-steps does on a shared daemon). Used by the
// long test (tests/validation/test_stability_map.cpp) and by ghostflow_stability_map, which
// prints the table of docs/results.md#the-stability-map.
#include "sim/scene.hpp"

#include <string>
#include <vector>

namespace ghostflow::validation {

struct MapCell {
  sim::ShapeType shape = sim::ShapeType::sphere;
  double beta = 10;
  double G = 0.03;
  sim::Integrator integrator = sim::Integrator::euler;
  double reynolds = 0;  // > 0: a Navier-Stokes fluid, which only euler steps (the spec layer's rule)
};

struct CellOutcome {
  std::string status;         // "succeeded", "failed", "refused"
  std::string code;           // the error code of a failure, "too_many_steps" for a refusal
  std::string message;
  double dt = 0;
  std::string dt_limited_by;
  long steps = 0;
  double t_reached = 0;
  double wall_s = 0;
  double taylor_D = 0;        // at the end (succeeded)
  double area_change = 0;     // A/A0 - 1 at the end (succeeded)
  double gmres_mean = 0;      // iterations per solve (implicit steps)
  std::vector<std::string> warnings;
  bool finite = true;         // every stored sample value finite
};

// Every cell: {sphere, 2:1 oblate, biconcave} x beta {10, 100, 1e3, 1e4, 8.3e4} x
// G {0.005, 0.03, 0.3, 1} x {euler, rk2, semi_implicit, ros2}, at the given Reynolds number.
std::vector<MapCell> stability_map_cells(double reynolds = 0);
// Evans-Skalak membrane, mesh n = 18 (edges below h at rest), box 4a on 32^3, dt "auto", to gd*t = end.
sim::Scene cell_scene(const MapCell& cell, double end);
CellOutcome run_cell(const MapCell& cell, double end, long max_steps, int threads);
std::string markdown_header();
std::string markdown_row(const MapCell& cell, const CellOutcome& out);

}  // namespace ghostflow::validation
