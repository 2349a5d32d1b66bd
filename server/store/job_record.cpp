#include "store/job_record.hpp"

namespace ghostflow::server {

namespace {

constexpr std::pair<JobStatus, const char*> names[] = {
    {JobStatus::queued, "queued"},       {JobStatus::running, "running"},
    {JobStatus::succeeded, "succeeded"}, {JobStatus::failed, "failed"},
    {JobStatus::cancelled, "cancelled"},
};

}  // namespace

const char* to_string(JobStatus s) {
  for (const auto& [value, name] : names)
    if (value == s) return name;
  return "failed";
}

std::optional<JobStatus> job_status_from(std::string_view s) {
  for (const auto& [value, name] : names)
    if (s == name) return value;
  return std::nullopt;
}

bool is_finished(JobStatus s) {
  return s == JobStatus::succeeded || s == JobStatus::failed || s == JobStatus::cancelled;
}

}  // namespace ghostflow::server
