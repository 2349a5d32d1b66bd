#include "api_client.hpp"

#include <boost/url/encode.hpp>
#include <boost/url/rfc/unreserved_chars.hpp>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

std::string what_of(int status, const std::vector<ApiError::Detail>& details) {
  std::string s = "HTTP " + std::to_string(status);
  if (!details.empty()) {
    const auto& d = details.front();
    s += ": " + (d.path.empty() ? "" : d.path + ": ") + d.message + (d.code.empty() ? "" : " [" + d.code + "]");
  }
  return s;
}

std::string string_member(const json& o, const char* key) {
  const auto it = o.find(key);
  return it != o.end() && it->is_string() ? it->get<std::string>() : std::string();
}

ApiError::Detail detail_of(const json& e) {
  if (!e.is_object()) return {};
  return {string_member(e, "code"), string_member(e, "message"), string_member(e, "path")};
}

// An id is one path segment whatever characters it holds.
std::string segment(const std::string& id) { return boost::urls::encode(id, boost::urls::unreserved_chars); }

std::vector<std::pair<std::string, std::string>> page_of(const ListQuery& q) {
  return {{"limit", std::to_string(q.limit)}, {"offset", std::to_string(q.offset)}};
}

}  // namespace

ApiError::ApiError(int s, std::vector<Detail> d)
    : std::runtime_error(what_of(s, d)), status(s), details(std::move(d)) {}

ApiError api_error_from(int status, const std::string& body) {
  std::vector<ApiError::Detail> details;
  const json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_object() && j.contains("error")) {
    const auto first = detail_of(j["error"]);
    details.push_back(first);
    // "errors" repeats the first one and adds the rest: keep each once.
    if (j.contains("errors") && j["errors"].is_array())
      for (const auto& e : j["errors"]) {
        const auto d = detail_of(e);
        if (d.path != first.path || d.code != first.code || d.message != first.message) details.push_back(d);
      }
  } else {
    // Not ours (a proxy, a crash page): show the start of it rather than nothing.
    std::string text = body.substr(0, 200);
    for (char& c : text)
      if (c == '\n' || c == '\r') c = ' ';
    details.push_back({"", text.empty() ? "empty answer" : text, ""});
  }
  return ApiError(status, std::move(details));
}

HttpResponse ApiClient::call(Method m, const std::string& target, const std::string& body) const {
  HttpResponse r = http_.request(m, target, body);
  if (r.status < 200 || r.status >= 300) throw api_error_from(r.status, r.body);
  return r;
}

json ApiClient::call_json(Method m, const std::string& target, const std::string& body) const {
  const HttpResponse r = call(m, target, body);
  json j = json::parse(r.body, nullptr, false);
  if (j.is_discarded())
    throw ConnectionError(http_.server().text, "the answer to " + target + " is not JSON");
  return j;
}

std::string ApiClient::job_path(const std::string& id, const std::string& tail) const {
  return "/v1/jobs/" + segment(id) + tail;
}

std::string ApiClient::sweep_path(const std::string& id, const std::string& tail) const {
  return "/v1/sweeps/" + segment(id) + tail;
}

json ApiClient::submit(const std::string& job_text, bool dry_run, std::optional<int> priority) const {
  std::vector<std::pair<std::string, std::string>> query;
  if (dry_run) query.emplace_back("dry_run", "true");
  if (priority) query.emplace_back("priority", std::to_string(*priority));
  return call_json(Method::post, server().target("/v1/jobs", query), job_text);
}

json ApiClient::plan(const json& job, double tolerance, const std::string& quantity) const {
  const json body = {{"job", job}, {"tolerance", tolerance}, {"quantity", quantity}};
  return call_json(Method::post, server().target("/v1/plan", {}), body.dump());
}

json ApiClient::list(const ListQuery& q) const {
  std::vector<std::pair<std::string, std::string>> query;
  if (q.status) query.emplace_back("status", *q.status);
  for (auto& p : page_of(q)) query.push_back(std::move(p));
  return call_json(Method::get, server().target("/v1/jobs", query));
}

json ApiClient::job(const std::string& id) const { return call_json(Method::get, server().target(job_path(id))); }

json ApiClient::cancel(const std::string& id) const {
  return call_json(Method::post, server().target(job_path(id, "/cancel")));
}

json ApiClient::result(const std::string& id) const {
  return call_json(Method::get, server().target(job_path(id, "/result")));
}

json ApiClient::health() const { return call_json(Method::get, server().target("/v1/health")); }

json ApiClient::me() const { return call_json(Method::get, server().target("/v1/users/me")); }

json ApiClient::sweeps(const ListQuery& q) const { return call_json(Method::get, server().target("/v1/sweeps", page_of(q))); }

json ApiClient::sweep(const std::string& id) const { return call_json(Method::get, server().target(sweep_path(id))); }

json ApiClient::sweep_table(const std::string& id) const {
  return call_json(Method::get, server().target(sweep_path(id, "/table")));
}

json ApiClient::cancel_sweep(const std::string& id) const {
  return call_json(Method::post, server().target(sweep_path(id, "/cancel")));
}

Download ApiClient::fetch(const std::string& id, const std::string& what, const std::string& format,
                          const std::vector<std::string>& fields) const {
  std::vector<std::pair<std::string, std::string>> query;
  if (!fields.empty()) {
    std::string list;
    for (const auto& f : fields) list += (list.empty() ? "" : ",") + f;
    query.emplace_back("fields", list);
  }
  query.emplace_back("format", format);
  const HttpResponse r = call(Method::get, server().target(job_path(id, "/" + what), query));
  return {r.content_type, r.body};
}

json ApiClient::snapshots(const std::string& id) const {
  return call_json(Method::get, server().target(job_path(id, "/snapshots")));
}

std::string ApiClient::download(const std::string& path) const { return call(Method::get, server().target(path)).body; }

}  // namespace ghostflow::cli
