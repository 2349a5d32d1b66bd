#include "api/job_admission.hpp"

#include "api/api_error.hpp"
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "spec/json_input.hpp"

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

int threads_for(const json& job, int threads_per_job) {
  const json::json_pointer p("/numerics/threads");
  if (job.contains(p) && job.at(p).is_number_integer()) return std::min(job.at(p).get<int>(), threads_per_job);
  return threads_per_job;
}

}  // namespace

std::variant<json, ApiResponse> parse_body(const std::string& body) {
  auto parsed = spec::parse_json_input(body);
  if (auto* error = std::get_if<spec::JsonInputError>(&parsed)) return api_error(error->code, error->message);
  return std::move(std::get<json>(parsed));
}

std::variant<AdmittedJob, ApiResponse> admit_job(const std::string& body, std::optional<long long> query_priority,
                                                 const ServerLimits& limits, int threads_per_job) {
  auto parsed = parse_body(body);
  if (auto* refusal = std::get_if<ApiResponse>(&parsed)) return std::move(*refusal);
  return admit_job_value(std::move(std::get<json>(parsed)), query_priority, limits, threads_per_job);
}

std::variant<AdmittedJob, ApiResponse> admit_job_value(json spec, std::optional<long long> query_priority,
                                                       const ServerLimits& limits, int threads_per_job,
                                                       const std::string& context, const std::string& path_prefix) {
  AdmittedJob job;
  job.spec = std::move(spec);
  std::vector<spec::SpecError> errors;
  const auto body_priority = take_priority(job.spec, errors);
  job.priority = query_priority ? int(*query_priority) : body_priority.value_or(0);
  try {
    job.scene = spec::parse_job(job.spec);
  } catch (const spec::SpecException& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  if (errors.empty()) errors = check_limits(job.scene, limits);
  if (!errors.empty()) {
    for (auto& e : errors) {
      e.message = context + e.message;
      e.path = path_prefix + e.path;
    }
    return spec_error_response(spec::SpecException(std::move(errors)));
  }

  job.scene.numerics.threads = threads_for(job.spec, threads_per_job);
  job.normalised = spec::normalised_spec(job.scene, job.spec);
  return job;
}

}  // namespace ghostflow::server
