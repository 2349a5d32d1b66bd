#pragma once
// The daemon's HTTP API (/v1/...) as functions: each returns the decoded answer of a 2xx response
// and turns anything else into ApiError carrying the daemon's {code, message, path}.
#include "http_client.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ghostflow::cli {

// The daemon answered, and said no: 400 malformed JSON, 422 invalid spec, 404 unknown job or sweep,
// 409 wrong state, 413 too large (or 5xx: it broke).
struct ApiError : std::runtime_error {
  struct Detail {
    std::string code, message, path;
  };
  ApiError(int status, std::vector<Detail> details);
  int status;
  std::vector<Detail> details;  // the first is the "error" member; then any further "errors"
};

// Decodes an error body; tolerates a body that is not the documented JSON (a proxy's HTML page).
ApiError api_error_from(int status, const std::string& body);

struct ListQuery {
  std::optional<std::string> status;
  int limit = 20;
  int offset = 0;
};

struct Download {
  std::string content_type;
  std::string body;  // as sent: JSON or CSV text
};

class ApiClient {
 public:
  explicit ApiClient(HttpClient http) : http_(std::move(http)) {}

  // {"id": ...}; for a job with "sweep", {"sweep_id": ..., "jobs": [ids]}; or the dry-run answer
  // (normalised spec and estimates; of a sweep: its axes, children and total estimate).
  nlohmann::json submit(const std::string& job_text, bool dry_run, std::optional<int> priority = {}) const;
  nlohmann::json list(const ListQuery& q) const;                           // {"jobs": [...], "total": n}
  nlohmann::json job(const std::string& id) const;                         // status and progress
  nlohmann::json cancel(const std::string& id) const;
  nlohmann::json result(const std::string& id) const;
  nlohmann::json health() const;
  nlohmann::json me() const;  // GET /v1/users/me: who the daemon takes the caller for, quotas, usage
  // POST /v1/plan: the cheapest resolution predicted to meet `tolerance` on `quantity`.
  nlohmann::json plan(const nlohmann::json& job, double tolerance, const std::string& quantity) const;

  // Sweeps: families of jobs from one submission. `q.status` is not sent (sweeps have no such
  // filter); limit and offset page as for jobs.
  nlohmann::json sweeps(const ListQuery& q) const;                     // {"sweeps": [...], "total": n}
  nlohmann::json sweep(const std::string& id) const;                   // summary, counts, "jobs"
  nlohmann::json sweep_table(const std::string& id) const;             // per child values and errors
  nlohmann::json cancel_sweep(const std::string& id) const;            // {"cancelled": n, "cancel_requested": m}
  // series, histograms or profiles, as JSON or CSV; `fields` selects series columns (empty: all).
  Download fetch(const std::string& id, const std::string& what, const std::string& format,
                 const std::vector<std::string>& fields = {}) const;

  // {"snapshots": [{"name", "t", "bytes", "url", "vtp": {"name", "url"}}], "collection": {"name", "url"}}
  nlohmann::json snapshots(const std::string& id) const;
  // GET of a path the daemon named (a snapshot's url): the bytes as sent.
  std::string download(const std::string& path) const;

  const ServerUrl& server() const { return http_.server(); }

 private:
  HttpResponse call(Method m, const std::string& target, const std::string& body = {}) const;
  nlohmann::json call_json(Method m, const std::string& target, const std::string& body = {}) const;
  std::string job_path(const std::string& id, const std::string& tail = "") const;
  std::string sweep_path(const std::string& id, const std::string& tail = "") const;

  HttpClient http_;
};

}  // namespace ghostflow::cli
