#include "job_view.hpp"

#include "text_format.hpp"

#include <ctime>
#include <initializer_list>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

// The first of `keys` that holds a number.
std::optional<double> number_at(const json& o, std::initializer_list<const char*> keys) {
  if (!o.is_object()) return std::nullopt;
  for (const char* k : keys) {
    const auto it = o.find(k);
    if (it != o.end() && it->is_number()) return it->get<double>();
  }
  return std::nullopt;
}

std::string string_at(const json& o, std::initializer_list<const char*> keys) {
  if (!o.is_object()) return {};
  for (const char* k : keys) {
    const auto it = o.find(k);
    if (it != o.end() && it->is_string()) return it->get<std::string>();
  }
  return {};
}

}  // namespace

std::string job_status(const json& job) { return string_at(job, {"status", "state"}); }

std::string job_id(const json& job) {
  if (job.is_object() && job.contains("id") && job["id"].is_number()) return job["id"].dump();
  return string_at(job, {"id", "job_id"});
}

std::string job_name(const json& job) {
  std::string name = string_at(job, {"name"});
  if (name.empty() && job.is_object() && job.contains("spec")) name = string_at(job["spec"], {"name"});
  return name;
}

std::string job_created(const json& job) {
  // An epoch number or an ISO 8601 string; either way shown as "YYYY-MM-DD HH:MM:SS" (UTC).
  if (const auto epoch = number_at(job, {"created", "created_at", "submitted", "submitted_at"})) {
    const std::time_t t = static_cast<std::time_t>(*epoch);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::gmtime(&t));
    return buf;
  }
  std::string s = string_at(job, {"created", "created_at", "submitted", "submitted_at"});
  if (s.size() >= 19 && s[10] == 'T') s[10] = ' ';
  return s.substr(0, 19);
}

ProgressView job_progress(const json& job) {
  ProgressView p;
  const json& pr = job.is_object() && job.contains("progress") ? job["progress"] : json::object();
  p.t = number_at(pr, {"t", "gd_t", "time", "gdt"});
  p.end = number_at(pr, {"end", "t_end", "end_t", "gd_t_end"});
  if (!p.end && job.is_object() && job.contains("spec")) {
    const json::json_pointer end("/spec/time/end");
    if (job.contains(end) && job.at(end).is_number()) p.end = job.at(end).get<double>();
  }
  p.fraction = number_at(pr, {"fraction", "done"});
  if (!p.fraction)
    if (const auto percent = number_at(pr, {"percent", "percentage"})) p.fraction = *percent / 100;
  if (!p.fraction && p.t && p.end && *p.end > 0) p.fraction = *p.t / *p.end;
  p.steps_per_s = number_at(pr, {"steps_per_s", "rate", "steps_per_second"});
  p.eta_s = number_at(pr, {"eta_s", "eta", "remaining_s"});
  p.wall_s = number_at(pr, {"wall_s", "elapsed_s", "wall"});
  if (!p.wall_s) p.wall_s = number_at(job, {"wall_s"});
  p.companion_t = number_at(pr, {"companion_t"});
  if (!p.end && p.t && p.fraction && *p.fraction > 0) p.end = *p.t / *p.fraction;
  return p;
}

bool is_final(const std::string& status) {
  return status == "succeeded" || status == "failed" || status == "cancelled";
}

std::string error_text(const json& error) {
  if (!error.is_object()) return error.is_string() ? error.get<std::string>() : std::string();
  std::string s = string_at(error, {"code"});
  const std::string message = string_at(error, {"message"});
  if (!message.empty()) s += (s.empty() ? "" : ": ") + message;
  std::string where;
  if (const auto step = number_at(error, {"step"})) where = "step " + format_count(*step);
  if (const auto t = number_at(error, {"t"})) where += (where.empty() ? "" : ", ") + std::string("gd*t ") + format_number(*t);
  if (!where.empty()) s += " (" + where + ")";
  return s;
}

}  // namespace ghostflow::cli
