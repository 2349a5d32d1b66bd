#include "result_summary.hpp"

#include "job_view.hpp"
#include "text_format.hpp"

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

std::optional<double> number_at(const json& j, const char* pointer) {
  const json::json_pointer p(pointer);
  if (j.contains(p) && j.at(p).is_number()) return j.at(p).get<double>();
  return std::nullopt;
}

// Last element of a numeric array at `pointer`.
std::optional<double> last_at(const json& j, const char* pointer) {
  const json::json_pointer p(pointer);
  if (!j.contains(p) || !j.at(p).is_array() || j.at(p).empty() || !j.at(p).back().is_number()) return std::nullopt;
  return j.at(p).back().get<double>();
}

}  // namespace

std::string result_summary(const json& result) {
  const std::string status = job_status(result);
  std::string s = status.empty() ? "finished" : status;

  if (const auto D = last_at(result, "/series/taylor_D")) {
    s += ": D = " + format_number(*D);
    if (const auto t = last_at(result, "/series/t")) s += " at gd*t = " + format_number(*t);
  }
  s += "\n";
  if (result.contains("error")) s += "  error: " + error_text(result["error"]) + "\n";

  const auto final_rel = number_at(result, "/reference/error/taylor_D_final_rel");
  const auto max_rel = number_at(result, "/reference/error/taylor_D_max_rel");
  if (final_rel || max_rel) {
    s += "  vs linear theory:";
    if (final_rel) s += " final " + format_percent(*final_rel, 2);
    if (final_rel && max_rel) s += ",";
    if (max_rel) s += " max " + format_percent(*max_rel, 2);
    s += " (relative error of D)\n";
  }
  if (const auto period = number_at(result, "/tank_treading/period"))
    s += "  tank-treading period: gd*T = " + format_number(*period) + "\n";

  if (const auto wall = number_at(result, "/runtime/wall_s")) {
    s += "  wall time " + format_duration(*wall);
    const auto steps = number_at(result, "/runtime/steps");
    const auto step_ms = number_at(result, "/runtime/step_ms");
    if (steps) s += " (" + format_count(*steps) + " steps" + (step_ms ? ", " + format_number(*step_ms, 3) + " ms/step" : "") + ")";
    s += "\n";
  }
  return s;
}

std::string status_summary(const json& job) {
  const std::string status = job_status(job);
  std::string s = (status.empty() ? std::string("finished") : status) + "\n";
  if (job.is_object() && job.contains("error") && !job["error"].is_null()) s += "  error: " + error_text(job["error"]) + "\n";
  if (const auto wall = job_progress(job).wall_s) s += "  wall time " + format_duration(*wall) + "\n";
  return s;
}

}  // namespace ghostflow::cli
