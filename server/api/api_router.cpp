#include "api/api_router.hpp"

#include "api/access_control.hpp"
#include "api/api_error.hpp"
#include "api/example_endpoints.hpp"
#include "api/job_deletion.hpp"
#include "api/job_endpoints.hpp"
#include "api/output_endpoints.hpp"
#include "api/service_endpoints.hpp"
#include "api/snapshot_endpoints.hpp"
#include "api/static_files.hpp"
#include "api/sweep_endpoints.hpp"
#include "plan/plan_endpoint.hpp"

#include <algorithm>
#include <charconv>
#include <string_view>

namespace ghostflow::server {

namespace {

using Handler = ApiResponse (*)(ApiContext&, const ApiCall&);

constexpr bool heavy = true;

// The query parameters an endpoint reads: any other is refused (invalid_parameter), so that a
// misspelt ?limt=10 or a parameter of another endpoint is not silently ignored.
using Params = std::vector<std::string_view>;
const Params none;
const Params list_params = {"limit", "offset", "owner"};
const Params page_params = {"after_seq", "limit", "format"};

struct Route {
  std::string_view method;
  std::vector<std::string_view> pattern;  // after "/v1"; "{id}" matches a job id, "{name}" any segment
  Handler handler;
  bool heavy = false;
  Params params = none;
};

const std::vector<Route>& routes() {
  // heavy: may read or encode a lot (every sample of a job, a sweep's results), or delete a
  // job's files: run on the handler pool, not on the I/O thread (see http/api_message.hpp).
  static const std::vector<Route> table = {
      {"GET", {"health"}, health},
      {"GET", {"schema"}, job_schema},
      {"GET", {"users", "me"}, user_me},
      {"GET", {"examples"}, example_jobs},
      {"POST", {"jobs"}, submit_job, false, {"dry_run", "priority"}},
      {"GET", {"jobs"}, list_jobs, false, {"status", "limit", "offset", "owner"}},
      {"GET", {"jobs", "{id}"}, get_job},
      {"DELETE", {"jobs", "{id}"}, delete_job, heavy},
      {"POST", {"jobs", "{id}", "cancel"}, cancel_job},
      {"GET", {"jobs", "{id}", "result"}, job_result, heavy},
      {"GET", {"jobs", "{id}", "series"}, job_series, heavy, {"after_seq", "limit", "format", "capsule", "fields"}},
      {"GET", {"jobs", "{id}", "histograms"}, job_histograms, heavy, page_params},
      {"GET", {"jobs", "{id}", "profiles"}, job_profiles, heavy, page_params},
      {"GET", {"jobs", "{id}", "events"}, job_events},
      {"GET", {"jobs", "{id}", "snapshots"}, job_snapshots, heavy},
      {"GET", {"jobs", "{id}", "snapshots", "{name}"}, job_snapshot_file, heavy},
      {"GET", {"sweeps"}, list_sweeps, false, list_params},
      {"GET", {"sweeps", "{id}"}, get_sweep, heavy},
      {"GET", {"sweeps", "{id}", "table"}, sweep_table, heavy},
      {"POST", {"sweeps", "{id}", "cancel"}, cancel_sweep},
      {"POST", {"plan"}, plan_job, heavy},
  };
  return table;
}

// segments[0] is "v1"; the pattern matches the rest.
bool matches(const Route& r, const std::vector<std::string>& segments) {
  if (segments.size() != r.pattern.size() + 1) return false;
  for (std::size_t i = 0; i < r.pattern.size(); ++i)
    if (r.pattern[i] != "{id}" && r.pattern[i] != "{name}" && r.pattern[i] != segments[i + 1]) return false;
  return true;
}

std::optional<std::string> id_segment(const Route& r, const std::vector<std::string>& segments) {
  for (std::size_t i = 0; i < r.pattern.size(); ++i)
    if (r.pattern[i] == "{id}") return segments[i + 1];
  return std::nullopt;
}

// The first query parameter `route` does not read, as its refusal.
std::optional<ApiResponse> refuse_unknown_params(const Route& route, const RequestTarget& target) {
  for (const auto& [key, value] : target.params) {
    if (std::find(route.params.begin(), route.params.end(), key) != route.params.end()) continue;
    std::string takes;
    for (const auto p : route.params) takes.append(takes.empty() ? "" : ", ").append(p);
    std::string where(route.method);
    where.append(" /v1");
    for (const auto segment : route.pattern) where.append("/").append(segment);
    return invalid_parameter(key, "not a parameter of " + where + (takes.empty() ? ", which takes none" : "; it takes " + takes));
  }
  return std::nullopt;
}

std::optional<long long> parse_id(const std::string& s) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v <= 0) return std::nullopt;
  return v;
}

// The one /v1 path that answers without a token: a probe (a load balancer, `until curl`) needs no
// credentials, and it tells nothing about anyone's jobs.
bool is_open(const std::vector<std::string>& segments) { return segments.size() == 2 && segments[1] == "health"; }

ApiResponse no_such_endpoint(const std::string& method, const std::string& target) {
  return api_error("not_found",
                   "no endpoint " + method + " " + target + "; the API is under /v1 (GET /v1/health, /v1/jobs, ...)");
}

}  // namespace

bool is_heavy_request(const ApiRequest& request) {
  const auto target = parse_target(request.target);
  if (!target) return false;
  for (const auto& route : routes())
    if (route.method == request.method && matches(route, target->segments)) return route.heavy;
  return false;
}

ApiResponse handle_api(ApiContext& ctx, const ApiRequest& request) {
  const auto target = parse_target(request.target);
  if (!target) return api_error("bad_target", "cannot parse the request target '" + request.target + "'");
  if (auto page = static_file(request, *target)) return std::move(*page);
  const auto& segments = target->segments;
  if (segments.empty() || segments[0] != "v1") return no_such_endpoint(request.method, request.target);
  // Before routing: without a valid token (where one is needed) nothing under /v1 is told, not
  // even which paths exist.
  Caller caller = Caller::anonymous();
  if (!is_open(segments)) {
    auto who = identify_caller(ctx, request);
    if (auto* refusal = std::get_if<ApiResponse>(&who)) return std::move(*refusal);
    caller = std::get<Caller>(who);
  }

  std::string allowed;
  for (const auto& route : routes()) {
    if (!matches(route, segments)) continue;
    if (route.method != request.method) {
      allowed += (allowed.empty() ? "" : ", ") + std::string(route.method);
      continue;
    }
    // Parameters first: an unknown one is refused the same for every id, so that the answer never
    // tells another user's job (404 below) from one that does not exist (404 in its handler).
    if (auto refusal = refuse_unknown_params(route, *target)) return std::move(*refusal);
    ApiCall call{*target, 0, request.body, caller};
    if (const auto segment = id_segment(route, segments)) {
      const auto id = parse_id(*segment);
      if (!id) {
        const bool sweep = route.pattern[0] == "sweeps";
        return api_error(sweep ? "unknown_sweep" : "unknown_job",
                         std::string("there is no ") + (sweep ? "sweep" : "job") + " '" + *segment +
                             "' (ids are positive integers)");
      }
      call.id = *id;
      if (auto refusal = refuse_unless_visible(ctx, caller, route.pattern[0], call.id)) return std::move(*refusal);
    }
    return route.handler(ctx, call);
  }
  if (!allowed.empty()) {
    auto r = api_error("method_not_allowed", request.method + " is not allowed here; use " + allowed);
    r.headers.emplace_back("Allow", allowed);
    return r;
  }
  return no_such_endpoint(request.method, request.target);
}

}  // namespace ghostflow::server
