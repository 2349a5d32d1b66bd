#include "job_table.hpp"

#include "job_view.hpp"
#include "text_format.hpp"
#include "text_table.hpp"

namespace ghostflow::cli {

using json = nlohmann::json;

std::string progress_cell(const json& job) {
  const ProgressView p = job_progress(job);
  const std::string status = job_status(job);
  if (!p.fraction) return status == "succeeded" ? "100.0 %" : "-";
  std::string cell = format_percent(*p.fraction);
  if (status == "running" && p.eta_s) cell += " ETA " + format_duration(*p.eta_s);
  return cell;
}

std::string jobs_table(const json& answer, int offset) {
  const json jobs = answer.is_object() && answer.contains("jobs") && answer["jobs"].is_array() ? answer["jobs"]
                                                                                                : json::array();
  if (jobs.empty()) return offset > 0 ? "no jobs at this offset\n" : "no jobs\n";

  TextTable table{{"ID", "NAME", "STATUS", "PROGRESS", "CREATED"}, {}, {}};
  for (const auto& j : jobs) table.rows.push_back({job_id(j), job_name(j), job_status(j), progress_cell(j), job_created(j)});
  std::string out = aligned_text(table);
  if (answer.contains("total") && answer["total"].is_number_integer())
    out += page_footer("jobs", offset, static_cast<long>(jobs.size()), answer["total"].get<long>());
  return out;
}

}  // namespace ghostflow::cli
