#pragma once
// A job spec (JSON: docs/jobs.md#fields and docs/api.md) -> a validated sim::Scene (the way back,
// the normalised spec, is normalised_spec.hpp). The field declarations in
// job_fields.hpp are the single source of truth for names, bounds, defaults and help (see
// documented_fields()); job_checks.cpp holds the checks across fields.
#include "spec_error.hpp"
#include "field_reader.hpp"
#include "sim/scene.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace ghostflow::spec {

// Most time steps one job may take (a guard against a typo in dt, not a physical limit).
inline constexpr double max_steps = 1e7;

// Bounds on what one job may ask the service to store, so that no request can make it hold or
// write an unbounded amount: the time series (end/every samples), the times of histograms,
// profiles and snapshots, and the snapshot volume (snapshots x membrane nodes: 100 snapshots of the
// paper's 7,778-node mesh, 13 of the largest mesh).
inline constexpr double max_samples = 1e5;
inline constexpr std::size_t max_output_times = 100;
inline constexpr double max_snapshot_nodes = 2e6;
inline constexpr std::size_t max_name_length = 100;
// Most capsules in one job (each is a mesh of its own; a guard, not a physical limit).
inline constexpr std::size_t max_capsules = 16;

// Throws SpecException listing every error found, each naming its JSON path.
sim::Scene parse_job(const nlohmann::json& job);

// Queue priority (the "priority" field): higher runs first, FIFO among equals.
inline constexpr int min_priority = -1000, max_priority = 1000;
// Takes "priority" out of a job, checked as its declaration says (an integer in [min_priority,
// max_priority], else an error at /priority); nullopt when the job has none.
std::optional<int> take_priority(nlohmann::json& job, std::vector<SpecError>& errors);

// Largest extent of the undeformed capsule, in units of the reference radius a (a sphere: 2).
double capsule_extent(const sim::ShapeSpec& shape);

// G = eta * gamma_dot * a / M from physical inputs (eta in cP, gamma_dot in 1/s, a in cm,
// M in dyn/cm): the conversion 1 cP = 0.01 P makes the product dimensionless.
double capillary_G(double viscosity_cP, double shear_rate_per_s, double radius_cm,
                   double modulus_dyn_per_cm);

}  // namespace ghostflow::spec
