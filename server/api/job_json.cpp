#include "api/job_json.hpp"

#include "store/unix_time.hpp"
#include "wire/job_progress.hpp"

#include <cmath>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

// Before the first flush of a run there is no stored progress: derive it from the spec.
// With "dt": "auto" the step count is the run's to decide: it appears with the first progress.
// (steps_total 0: not known yet).
json initial_progress(const json& normalised) {
  const json& dt = normalised.at("time").at("dt");
  wire::JobProgress p;
  p.t_end = normalised.at("time").at("end").get<double>();
  if (dt.is_number()) p.steps_total = std::lround(p.t_end / dt.get<double>());
  return wire::to_json(p);
}

}  // namespace

json job_json(const JobRecord& job, double now) {
  json j = {{"id", std::to_string(job.id)},
            {"name", job.name},
            {"status", to_string(job.status)},
            {"priority", job.priority},
            {"created_at", iso8601(job.created_at)},
            {"attempts", job.attempts}};
  if (job.owner) j["owner"] = *job.owner;  // absent for the anonymous user's jobs
  if (job.started_at) j["started_at"] = iso8601(*job.started_at);
  if (job.finished_at) j["finished_at"] = iso8601(*job.finished_at);
  if (job.started_at) j["wall_s"] = job.finished_at.value_or(now) - *job.started_at;

  json progress = job.progress ? json::parse(*job.progress, nullptr, false) : json();
  if (!progress.is_object() || progress.empty()) progress = initial_progress(json::parse(job.normalised_spec));
  // An ETA only means something while the job runs.
  if (job.status != JobStatus::running) progress.erase("eta_s");
  j["progress"] = progress;

  if (job.error) j["error"] = json::parse(*job.error, nullptr, false);
  if (job.sweep_id) {
    j["sweep_id"] = std::to_string(*job.sweep_id);
    j["settings"] = job.sweep_settings ? json::parse(*job.sweep_settings, nullptr, false) : json::object();
  }
  return j;
}

}  // namespace ghostflow::server
