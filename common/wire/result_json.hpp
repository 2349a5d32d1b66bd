#pragma once
// The result of a job as clients receive it (GET /v1/jobs/{id}/result, `ghostflowd run` stdout),
// in the shape docs/api.md documents (schema/result.schema.json). Only the parts the job produced are present, and no
// number in it is ever NaN or infinite (JSON has no such numbers; nlohmann would write null).
#include "sim/run/result_sink.hpp"
#include "sim/run/simulation.hpp"
#include "spec/spec_error.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace ghostflow::wire {

// `snapshot_files`: (time, file name) of the VTK snapshots written for this run.
nlohmann::json result_json(const std::string& id, const nlohmann::json& normalised_spec,
                           const sim::RunSummary& summary, const sim::MemorySink& sink,
                           const std::vector<std::pair<double, std::string>>& snapshot_files);

// [{"code", "message"}, ...]: a run's warnings (the result's "warnings"), or a scene's before it
// runs (the dry run's).
nlohmann::json warnings_json(const std::vector<sim::RunWarning>& warnings);

// {"error": {code, message, path} (the first error), "errors": [every error]}.
nlohmann::json spec_error_json(const spec::SpecException& e);

const char* to_string(sim::RunSummary::Status s);

}  // namespace ghostflow::wire
