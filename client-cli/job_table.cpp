#include "job_table.hpp"

#include "job_view.hpp"
#include "text_format.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;
using Row = std::array<std::string, 5>;

std::string progress_cell(const json& job) {
  const ProgressView p = job_progress(job);
  const std::string status = job_status(job);
  if (!p.fraction) return status == "succeeded" ? "100.0 %" : "-";
  std::string cell = format_percent(*p.fraction);
  if (status == "running" && p.eta_s) cell += " ETA " + format_duration(*p.eta_s);
  return cell;
}

}  // namespace

std::string jobs_table(const json& answer, int offset) {
  const json jobs = answer.is_object() && answer.contains("jobs") && answer["jobs"].is_array() ? answer["jobs"]
                                                                                                : json::array();
  if (jobs.empty()) return offset > 0 ? "no jobs at this offset\n" : "no jobs\n";

  std::vector<Row> rows{{"ID", "NAME", "STATUS", "PROGRESS", "CREATED"}};
  for (const auto& j : jobs) rows.push_back({job_id(j), job_name(j), job_status(j), progress_cell(j), job_created(j)});

  std::array<std::size_t, 5> width{};
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());

  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c)
      line += c + 1 < r.size() ? r[c] + std::string(width[c] - r[c].size() + 2, ' ') : r[c];
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  if (answer.contains("total") && answer["total"].is_number_integer()) {
    const long total = answer["total"].get<long>();
    const long shown_to = offset + static_cast<long>(jobs.size());
    if (total > shown_to || offset > 0)
      out += "jobs " + std::to_string(offset + 1) + "-" + std::to_string(shown_to) + " of " + std::to_string(total) +
             (total > shown_to ? " (--offset " + std::to_string(shown_to) + " for more)" : "") + "\n";
  }
  return out;
}

}  // namespace ghostflow::cli
