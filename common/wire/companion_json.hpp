#pragma once
// The companion estimate of a result's accuracy block (outputs.error_estimate, sim/companion_run.hpp)
// and the tolerance check that reads it:
//
//   accuracy.companion   {axis, order, ratio, finer, grid, mesh_n, dt (the integrator is the job's), status, wall_s,
//                         steps, estimates: {<final key>: {ours, companion, error, rel_error}}, note}
//                         error = factor |ours - companion|, factor 1/(r^p - 1) (r^p/(r^p - 1)
//                         for a finer companion): the Richardson estimate of two levels
//   accuracy.reference   "companion" when the job has no other reference (its errors are then the
//                        estimates' rel_error, as <quantity>_rel); a real reference stays the
//                        reference, the companion beside it
//   accuracy.tolerance, tolerance_quantity, tolerance_met, tolerance_reference
//                        for a job with outputs.error_estimate.tolerance: the relative error of
//                        the quantity by the best reference that has one (linear theory, paper,
//                        richardson), else by the companion; tolerance_met is absent when neither
//                        gives one
#include "final_values.hpp"
#include "sim/run/simulation.hpp"

#include <nlohmann/json.hpp>

namespace ghostflow::wire {

// Adds the companion block to `accuracy` (and makes it the reference where there is none).
void add_companion(nlohmann::json& accuracy, const sim::RunSummary& summary, const FinalValues& final);

// The tolerance verdict from the accuracy block as it now stands; `error_estimate` is the
// normalised spec's outputs.error_estimate (nothing happens without a tolerance in it).
void add_tolerance_verdict(nlohmann::json& accuracy, const nlohmann::json& error_estimate);

}  // namespace ghostflow::wire
