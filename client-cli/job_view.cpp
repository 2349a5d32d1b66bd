#include "job_view.hpp"

#include "text_format.hpp"
#include "wire/job_progress.hpp"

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

std::string job_status(const json& job) { return string_at(job, {"status"}); }

std::string job_id(const json& job) { return string_at(job, {"id"}); }

std::string job_name(const json& job) {
  std::string name = string_at(job, {"name"});
  if (name.empty() && job.is_object() && job.contains("spec")) name = string_at(job["spec"], {"name"});
  return name;
}

std::string job_created(const json& job) {
  // ISO 8601 (UTC), shown as "YYYY-MM-DD HH:MM:SS".
  std::string s = string_at(job, {"created_at"});
  if (s.size() >= 19 && s[10] == 'T') s[10] = ' ';
  return s.substr(0, 19);
}

ProgressView job_progress(const json& job) {
  ProgressView p;
  if (!job.is_object() || !job.contains("progress") || !job["progress"].is_object()) return p;
  // The daemon's shape (wire/job_progress.hpp), read by the same code that writes it.
  const wire::JobProgress w = wire::progress_of(job["progress"]);
  p.t = w.t;
  p.end = w.t_end;
  p.fraction = w.fraction;
  p.steps_per_s = w.steps_per_s;
  p.eta_s = w.eta_s;
  p.wall_s = w.wall_s;
  if (!(w.wall_s > 0)) p.wall_s = number_at(job, {"wall_s"});
  p.companion_t = w.companion_t;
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
