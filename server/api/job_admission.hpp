#pragma once
// A submitted body -> a job this daemon will run, or the response refusing it: 400 when it is not
// JSON, 422 (with JSON paths) when the spec layer or this server's limits reject it. Shared by
// POST /v1/jobs and its dry run, so that a dry run answers exactly what a submission would.
//
// The priority is the queue's: it comes from ?priority=N or a top-level "priority" key, which the
// spec layer declares and checks (spec::take_priority) and which is taken out of the stored job
// (the query wins when both are given).
#include "admission/server_limits.hpp"
#include "http/api_message.hpp"
#include "sim/scene.hpp"
#include "spec/job_spec.hpp"
#include "spec/spec_error.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ghostflow::server {

using spec::max_priority;
using spec::min_priority;
using spec::take_priority;

struct AdmittedJob {
  nlohmann::json spec;        // as submitted, without "priority"
  sim::Scene scene;
  nlohmann::json normalised;  // spec::normalised_spec, with the thread count this job will use
  int priority = 0;
};

// `threads_per_job`: the daemon's FFTW threads per job; a job's numerics.threads may ask for
// fewer, never more.
std::variant<AdmittedJob, ApiResponse> admit_job(const std::string& body, std::optional<long long> query_priority,
                                                 const ServerLimits& limits, int threads_per_job);

// The same for a body already parsed (a sweep's children). `context` prefixes every error message
// (e.g. "with domain.grid = 64: "), `path_prefix` every error path (a job inside a larger body,
// e.g. "/job" for a plan's).
std::variant<AdmittedJob, ApiResponse> admit_job_value(nlohmann::json job, std::optional<long long> query_priority,
                                                       const ServerLimits& limits, int threads_per_job,
                                                       const std::string& context = "",
                                                       const std::string& path_prefix = "");


// The body as JSON, or the 400 refusing it (malformed_json, json_too_complex): parsed within
// spec::JsonLimits, so that nothing deeper or larger than a job can hold is ever built.
std::variant<nlohmann::json, ApiResponse> parse_body(const std::string& body);

}  // namespace ghostflow::server
