#include "api/output_endpoints.hpp"

#include "api/api_error.hpp"
#include "api/job_endpoints.hpp"
#include "api/output_page.hpp"
#include "api/series_table.hpp"
#include "api/sweep_endpoints.hpp"
#include "log_text.hpp"
#include "sim/diagnostics/observables.hpp"
#include "store/output_tables.hpp"
#include "wire/sweep_table.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

json head(const JobRecord& job) { return {{"id", std::to_string(job.id)}, {"status", to_string(job.status)}}; }

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none: the job records no series)" : s;
}

// A capsule's columns: those its spec asks for, then any other of its fields found in the samples.
std::vector<std::string> available_columns(const JobRecord& job, const std::vector<SampleRow>& rows,
                                           std::size_t capsule) {
  auto columns = series_columns(json::parse(job.normalised_spec), capsule);
  if (rows.empty()) return columns;
  const json first = json::parse(rows.front().values_json);  // named: items() must not outlive it
  for (const auto& [key, value] : first.items()) {
    const auto k = sim::split_capsule_column(key);
    if (k.capsule == capsule && std::find(columns.begin(), columns.end(), k.column) == columns.end())
      columns.push_back(k.column);
  }
  return columns;
}

// ?capsule=N of a job with several capsules (default 0), or the 400 refusing it.
ParamOr<long long> capsule_param(const ApiCall& call, const JobRecord& job) {
  const long long count = (long long)capsule_count(json::parse(job.normalised_spec));
  return integer_param(call.target, "capsule", 0, count - 1);
}

// GET /v1/jobs/{id}/histograms and /profiles: one page of the stored rows, each as `entry` makes
// it, with its capsule when the job has several.
template <class Row, class Read, class Entry>
ApiResponse output_list(ApiContext& ctx, const ApiCall& call, const char* key, Read read, Entry entry) {
  const auto job = ctx.store.find(call.id);
  if (!job) return unknown_job(call.id);
  if (const std::string* format = call.target.param("format"); format && *format != "json")
    return invalid_parameter("format", std::string("the ") + key +
                                           " are served as JSON only (got '" + *format +
                                           "'); ghostflow fetch --what " + key + " --format csv writes their CSV");
  const auto page = page_request(call.target);
  if (const auto* refusal = std::get_if<ApiResponse>(&page)) return *refusal;
  const auto& p = std::get<PageRequest>(page);
  std::vector<Row> rows = read(ctx.store.db(), call.id, p.after_seq, p.rows_to_read());
  const auto next = cut_to_page(rows, p);
  const bool several = capsule_count(json::parse(job->normalised_spec)) > 1;
  json list = json::array();
  for (const auto& row : rows) {
    json e = entry(row);
    if (several) e["capsule"] = row.capsule;
    list.push_back(std::move(e));
  }
  json body = head(*job);
  body[key] = list;
  add_next_page(body, next);
  return json_response(200, body);
}

ApiResponse not_finished(const JobRecord& job) {
  return api_error("wrong_state", "job " + std::to_string(job.id) + " is " + to_string(job.status) +
                                      "; its result exists once it has finished (GET /v1/jobs/" +
                                      std::to_string(job.id) + " shows its progress, /series what it has recorded so far)");
}

}  // namespace

ApiResponse job_result(ApiContext& ctx, const ApiCall& call) {
  const auto job = ctx.store.find(call.id);
  if (!job) return unknown_job(call.id);
  if (!is_finished(job->status)) return not_finished(*job);
  // A child of a finished refinement sweep also reports its error against the sweep's
  // extrapolation (computed when asked: the sweep may finish long after this child). Its accuracy
  // block is made from the summary and put into the result by SQLite: the result (every sample)
  // is never parsed here. The stored result is served whatever happens in this extra.
  if (job->sweep_id) try {
      if (const auto table = finished_sweep_table(ctx, *job->sweep_id)) {
        const auto summary = ctx.store.summary(call.id);
        json light = summary ? json::parse(*summary, nullptr, false) : json();
        if (light.is_object() && light.contains("accuracy")) {
          const json before = light["accuracy"];
          wire::add_richardson(light, *table, std::to_string(job->id));
          if (light["accuracy"] != before)
            if (auto r = ctx.store.result_with(call.id, "$.accuracy", light["accuracy"].dump()))
              return {200, "application/json", std::move(*r), {}};
        }
      }
    } catch (const std::exception& e) {
      spdlog::warn("job.result id={} sweep comparison skipped: error={}", job->id, log_quoted(e.what()));
    }
  auto result = ctx.store.result(call.id);
  if (!result || result->empty()) return not_finished(*job);
  return {200, "application/json", std::move(*result), {}};
}

ApiResponse job_series(ApiContext& ctx, const ApiCall& call) {
  const auto job = ctx.store.find(call.id);
  if (!job) return unknown_job(call.id);

  const std::string* format = call.target.param("format");
  const bool csv = format && *format == "csv";
  if (format && !csv && *format != "json") return invalid_parameter("format", "must be json or csv (got '" + *format + "')");
  const auto page = page_request(call.target);
  if (const auto* refusal = std::get_if<ApiResponse>(&page)) return *refusal;
  const auto& p = std::get<PageRequest>(page);

  const auto capsule = capsule_param(call, *job);
  if (const auto* refusal = std::get_if<ApiResponse>(&capsule)) return *refusal;

  SeriesTable table;
  table.capsule = std::size_t(std::get<0>(capsule).value_or(0));
  table.rows = read_samples(ctx.store.db(), call.id, p.after_seq, p.rows_to_read());
  const auto next = cut_to_page(table.rows, p);
  const auto available = available_columns(*job, table.rows, table.capsule);
  if (const auto fields = list_param(call.target, "fields")) {
    if (fields->empty())
      return invalid_parameter("fields", "names no column; leave it out for all of them: " + joined(available));
    for (std::size_t i = 0; i < fields->size(); ++i) {
      const std::string& f = (*fields)[i];
      if (std::find(available.begin(), available.end(), f) == available.end())
        return invalid_parameter("fields", "job " + std::to_string(call.id) + " records no series '" + f +
                                               "'; it records: " + joined(available));
      if (std::find(fields->begin(), fields->begin() + long(i), f) != fields->begin() + long(i))
        return invalid_parameter("fields", "names '" + f + "' twice");
    }
    table.columns = *fields;
  } else {
    table.columns = available;
  }

  if (csv) {
    ApiResponse r{200, "text/csv; charset=utf-8", to_csv(table), {}};
    if (next) r.headers.emplace_back("X-Next-After-Seq", std::to_string(*next));
    return r;
  }
  json body = head(*job);
  if (capsule_count(json::parse(job->normalised_spec)) > 1) body["capsule"] = table.capsule;
  body["columns"] = table.columns;
  body["count"] = table.rows.size();
  body["series"] = to_json(table);
  add_next_page(body, next);
  return json_response(200, body);
}

ApiResponse job_histograms(ApiContext& ctx, const ApiCall& call) {
  return output_list<HistogramRow>(ctx, call, "histograms", read_histograms, [](const HistogramRow& h) {
    return json{{"seq", h.seq}, {"t", h.t}, {"bin_width", h.bin_width}, {"centres", json::parse(h.centres)},
                {"weights", json::parse(h.weights)}};
  });
}

ApiResponse job_profiles(ApiContext& ctx, const ApiCall& call) {
  return output_list<ProfileRow>(ctx, call, "profiles", read_profiles, [](const ProfileRow& p) {
    return json{{"seq", p.seq}, {"t", p.t}, {"loops", json::parse(p.loops)}};
  });
}

}  // namespace ghostflow::server
