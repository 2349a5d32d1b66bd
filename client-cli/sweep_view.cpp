#include "sweep_view.hpp"

#include "job_table.hpp"
#include "sweep_settings.hpp"
#include "text_format.hpp"
#include "text_table.hpp"

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

long count_at(const json& counts, const char* key) {
  const auto it = counts.find(key);
  return it != counts.end() && it->is_number() ? it->get<long>() : 0;
}

const json& jobs_of(const json& sweep) {
  static const json none = json::array();
  return sweep.is_object() && sweep.contains("jobs") && sweep["jobs"].is_array() ? sweep["jobs"] : none;
}

const json& axes_of(const json& sweep) {
  static const json none = json::array();
  return sweep.is_object() && sweep.contains("axes") ? sweep["axes"] : none;
}

// A child's last column: where it is while it runs, what it cost once it ended.
std::string progress_or_wall(const json& job) {
  const std::string status = job_status(job);
  if (is_final(status))
    if (const auto wall = job_progress(job).wall_s) return format_duration(*wall);
  return progress_cell(job);
}

}  // namespace

SweepCounts sweep_counts(const json& sweep) {
  SweepCounts c;
  if (sweep.is_object() && sweep.contains("counts") && sweep["counts"].is_object()) {
    const json& k = sweep["counts"];
    c = {count_at(k, "queued"), count_at(k, "running"), count_at(k, "succeeded"), count_at(k, "failed"),
         count_at(k, "cancelled")};
    return c;
  }
  for (const auto& j : jobs_of(sweep)) {
    const std::string s = job_status(j);
    if (s == "queued") ++c.queued;
    else if (s == "running") ++c.running;
    else if (s == "succeeded") ++c.succeeded;
    else if (s == "failed") ++c.failed;
    else if (s == "cancelled") ++c.cancelled;
  }
  return c;
}

std::string counts_text(const SweepCounts& c) {
  std::string s;
  const std::pair<long, const char*> parts[] = {
      {c.succeeded, "succeeded"}, {c.failed, "failed"}, {c.cancelled, "cancelled"}, {c.running, "running"}, {c.queued, "queued"}};
  for (const auto& [n, name] : parts)
    if (n > 0) s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + name;
  return s.empty() ? "no jobs" : s;
}

bool sweep_is_final(const json& sweep) {
  if (job_status(sweep) == "finished") return true;
  const SweepCounts c = sweep_counts(sweep);
  return c.total() > 0 && c.queued == 0 && c.running == 0;
}

std::string sweeps_table(const json& answer, int offset) {
  const json sweeps = answer.is_object() && answer.contains("sweeps") && answer["sweeps"].is_array() ? answer["sweeps"]
                                                                                                      : json::array();
  if (sweeps.empty()) return offset > 0 ? "no sweeps at this offset\n" : "no sweeps\n";

  TextTable table{{"ID", "NAME", "STATUS", "JOBS", "CREATED"}, {}, {}};
  for (const auto& s : sweeps)
    table.rows.push_back({job_id(s), job_name(s), job_status(s), counts_text(sweep_counts(s)), job_created(s)});
  std::string out = aligned_text(table);
  if (answer.contains("total") && answer["total"].is_number_integer())
    out += page_footer("sweeps", offset, static_cast<long>(sweeps.size()), answer["total"].get<long>());
  return out;
}

std::string sweep_jobs_table(const json& sweep) {
  std::string out = "sweep " + job_id(sweep);
  if (const auto name = job_name(sweep); !name.empty()) out += " " + name;
  const std::string status = job_status(sweep);
  out += ": " + (status.empty() ? std::string("?") : status) + " (" + counts_text(sweep_counts(sweep)) + ")\n";

  const json& jobs = jobs_of(sweep);
  if (jobs.empty()) return out + "no jobs\n";
  const auto paths = axis_paths(axes_of(sweep));
  TextTable table;
  table.header.push_back("ID");
  for (const auto& p : paths) table.header.push_back(p);
  table.header.insert(table.header.end(), {"STATUS", "PROGRESS"});
  std::string failures;
  for (const auto& j : jobs) {
    const json settings = j.contains("settings") ? j["settings"] : json::object();
    std::vector<std::string> row{job_id(j)};
    for (const auto& p : paths) row.push_back(setting_text(settings, p));
    row.push_back(job_status(j));
    row.push_back(progress_or_wall(j));
    table.rows.push_back(std::move(row));
    if (j.contains("error") && !j["error"].is_null())
      failures += "job " + job_id(j) + " " + job_status(j) + ": " + error_text(j["error"]) + "\n";
  }
  return out + aligned_text(table) + failures;
}

SweepProgress sweep_progress(const json& sweep) {
  const SweepCounts c = sweep_counts(sweep);
  SweepProgress p;
  p.status = "sweep " + job_id(sweep) + ": " + counts_text(c);
  const json& jobs = jobs_of(sweep);
  if (jobs.empty()) return p;
  double sum = 0;
  for (const auto& j : jobs) {
    if (is_final(job_status(j))) sum += 1;
    else if (const auto f = job_progress(j).fraction) sum += *f;
  }
  p.progress.fraction = sum / static_cast<double>(jobs.size());
  return p;
}

std::string sweep_cancel_text(const std::string& id, const json& answer) {
  const long cancelled = answer.is_object() ? count_at(answer, "cancelled") : 0;
  const long requested = answer.is_object() ? count_at(answer, "cancel_requested") : 0;
  if (cancelled == 0 && requested == 0) return "sweep " + id + ": nothing left to cancel\n";
  // A running child stops at its next step: "requested" says it has not yet.
  return "sweep " + id + ": cancelled " + std::to_string(cancelled) + ", cancel requested " + std::to_string(requested) + "\n";
}

}  // namespace ghostflow::cli
