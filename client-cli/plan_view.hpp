#pragma once
// What `ghostflow plan` prints of a POST /v1/plan answer, and how `submit --tolerance` turns the
// plan's choice into the job it submits.
#include "text_table.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

// RANK, GRID, MESH N, INTEGRATOR, DT, PREDICTED ERROR, RUN (s), +COMPANION (s), MODEL: the choice
// first, then the runner-ups.
TextTable plan_table(const nlohmann::json& answer);
// The heading, the table and the model's constants with where each came from.
std::string plan_text(const nlohmann::json& answer);

// The plan's chosen job with outputs.error_estimate: a companion along the axis the plan
// predicts to dominate the error, and the tolerance, so that its result says whether it was met.
nlohmann::json planned_job(const nlohmann::json& answer, double tolerance, const std::string& quantity);

}  // namespace ghostflow::cli
