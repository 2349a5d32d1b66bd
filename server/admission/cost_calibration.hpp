#pragma once
// The per-step cost constants of this machine, measured once by the daemon at its first start and
// kept in <data>/cost_model.json: the engine's own step (sim::CoupledSystem) timed on three small
// scenes, fitted by least squares to step_s = fluid * N^3 log2 N + node * nodes (one thread).
#include <filesystem>
#include <string>

namespace ghostflow::server {

struct CostConstants {
  double fluid_s_per_unit = 3.5e-9;  // seconds per N^3 log2 N of one Stokes solve (one thread)
  double node_s = 4.2e-7;            // seconds per membrane node per step (forces, spread, interp)
  std::string source = "built-in";   // "built-in", or "calibrated <UTC time>"
};

// Times the engine on this machine (about a second).
CostConstants calibrate_cost_model();
// Reads <data>/cost_model.json, or calibrates and writes it when it is missing or unreadable.
CostConstants load_or_calibrate(const std::filesystem::path& data_dir);

}  // namespace ghostflow::server
