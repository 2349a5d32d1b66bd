#include "error_codes.hpp"

#include <stdexcept>
#include <string>

namespace ghostflow::wire {

const std::vector<ErrorCode>& error_codes() {
  using S = ErrorSource;
  static const std::vector<ErrorCode> table = {
      {"malformed_json", S::request, 400, "the body is not JSON: a syntax error, bytes that are not UTF-8, a number beyond a double, a key twice in one object"},
      {"json_too_complex", S::request, 400, "the body nests deeper than 32 levels or holds more than 100,000 values"},
      {"invalid_parameter", S::request, 400, "a query parameter is not understood"},
      {"bad_target", S::request, 400, "the request target cannot be parsed"},
      {"malformed_request", S::request, 400, "the request is not valid HTTP/1.1 (its request line, a header, Content-Length or chunked body); the connection is closed after the answer"},
      {"not_found", S::request, 404, "no such endpoint"},
      {"method_not_allowed", S::request, 405, "the path exists but takes another method (see the Allow header)"},
      {"body_too_large", S::request, 413, "the body is larger than --max-body"},
      {"headers_too_large", S::request, 431, "the request line and headers together exceed 16 KiB"},
      {"forbidden_origin", S::request, 403, "the request carries an Origin other than the daemon's own: web pages cannot drive it"},
      {"foreign_host", S::request, 403, "a daemon on loopback got a Host that is not a loopback name (DNS rebinding)"},
      {"unauthorized", S::request, 401, "the daemon needs a token (--auth: a token was ever created in its store, or it listens beyond loopback) and the request carries none, or one that is unknown or revoked (WWW-Authenticate: Bearer)"},

      {"unknown_job", S::server, 404, "no such job"},
      {"unknown_sweep", S::server, 404, "no such sweep"},
      {"unknown_snapshot", S::server, 404, "a job has no snapshot file of that name (GET /v1/jobs/{id}/snapshots lists them)"},
      {"wrong_state", S::server, 409, "a result asked for before the job finished; a finished job cancelled; a running job deleted"},
      {"limit_exceeded", S::server, 422, "the job exceeds one of this daemon's limits (--max-grid, --max-mesh-n, --max-steps, --max-priority-per-user)"},
      {"quota_exceeded", S::server, 429, "the token's user already has --max-jobs-per-user jobs queued or running (Retry-After says when to try again)"},
      {"storage_quota_exceeded", S::server, 507, "the token's user keeps --max-stored-per-user bytes (results, series, snapshots, checkpoints), or this submission's estimate would pass it: delete finished jobs (GET /v1/users/me shows the usage)"},
      {"queue_full", S::server, 503, "--max-queue jobs are already queued (Retry-After says when to try again)"},
      {"server_busy", S::server, 503, "the answers not yet taken by their clients hold --max-reply-memory; this one waited 10 s for room (Retry-After)"},
      {"insufficient_storage", S::server, 503, "the daemon's disk has less free space than --min-free-disk: nothing is accepted or started until it is freed (Retry-After)"},
      {"too_many_connections", S::server, 503, "--max-connections are open, or --max-connections-per-client from this address (Retry-After says when to try again)"},
      {"tolerance_unreachable", S::server, 422, "POST /v1/plan: no resolution within this daemon's limits is predicted to meet the tolerance (the answer gives the best achievable error and its cost)"},
      {"internal_error", S::server, 500, "the daemon failed to answer (its log has the details), or a job failed on a bug"},

      {"wrong_type", S::spec, 422, "a value of the wrong JSON type"},
      {"out_of_range", S::spec, 422, "a number outside its bounds"},
      {"unknown_value", S::spec, 422, "a string that is not one of the accepted choices"},
      {"unknown_field", S::spec, 422, "a field that is not declared, or does not apply with the other settings"},
      {"missing_field", S::spec, 422, "a required field is missing"},
      {"conflicting_fields", S::spec, 422, "two fields that say the same thing both given"},
      {"incompatible_fields", S::spec, 422, "settings that cannot run together (imposed shear or rk2 with reynolds > 0, ...)"},
      {"odd_grid", S::spec, 422, "domain.grid is odd"},
      {"box_too_small", S::spec, 422, "the box does not hold the capsule plus the kernel's reach"},
      {"overlapping_capsules", S::spec, 422, "two capsules (or one and the other's periodic image) overlap at t = 0"},
      {"too_many_steps", S::spec, 422, "time.end / time.dt exceeds 1e7 steps (for dt auto, with the dt it predicts)"},
      {"too_many_samples", S::spec, 422, "time.end / outputs.every exceeds 1e5 samples"},
      {"too_many_items", S::spec, 422, "an array longer than its field allows"},
      {"too_long", S::spec, 422, "a string longer than its field allows"},
      {"too_much_output", S::spec, 422, "snapshots x mesh nodes exceeds 2e6"},
      {"invalid_name", S::spec, 422, "a name with characters outside its alphabet"},
      {"invalid_path", S::spec, 422, "a sweep key that is not a settable dotted path"},
      {"too_many_children", S::spec, 422, "a sweep that expands into more than 256 jobs"},
      {"repeated_value", S::spec, 422, "a sweep axis that lists one value twice (two identical children)"},
      {"too_many_errors", S::spec, 422, "more than 100 errors: the first 100 are listed"},
      {"unstable_time_step", S::spec, 422, "a time step the explicit advection of a Navier-Stokes run cannot take"},

      {"numerical_instability", S::job, 0, "the run blew up; the error names the step, the time and the largest stable dt"},
      {"implicit_solve_failed", S::job, 0, "a semi_implicit or ros2 step's GMRES solve missed its tolerance; the error names the step, the time, the residual and what to change"},
      {"capsules_interpenetrated", S::job, 0, "a node of one capsule passed into another (their gap fell below what the grid resolves); the error names the step, the time, the pair and what to change"},
      {"cancelled", S::job, 0, "the job was cancelled"},
      {"worker_crashed", S::job, 0, "the daemon or the job's own process stopped uncleanly (crash, SIGKILL) while the job ran, --max-attempts times; it is not run again"},
      {"out_of_memory", S::job, 0, "the job needed more memory than its process may use (its estimate with a margin, or --job-memory-limit); make it smaller or raise the limit"},
      {"invalid_spec", S::job, 0, "a stored job no longer parses (a daemon upgrade tightened validation)"},
      {"unwritable_snapshot_dir", S::job, 0, "the snapshot directory could not be created"},
      {"store_error", S::job, 0, "the job store failed while the job ran"},
      {"wall_time_exceeded", S::job, 0, "one run of the job took longer than --max-job-wall; it was stopped after a checkpoint, its outputs so far kept"},

      {"under_resolved_membrane", S::warning, 0, "element edges grew longer than the grid spacing: the kernel leaks between nodes"},
      {"membrane_wrinkling", S::warning, 0, "neighbouring elements meet at more than 30 degrees: the membrane wrinkles or folds at the mesh scale"},
      {"unresolved_inertia", S::warning, 0, "the cell Reynolds number exceeds 2: the grid does not resolve the flow at this Reynolds number"},
      {"capsules_in_contact", S::warning, 0, "two capsules came closer than the grid spacing: the film between them is not resolved"},
      {"membrane_area_locking", S::warning, 0, "the area modulus exceeds 1e5 eta gamma_dot a (1e6 on node patches): the areas lock the membrane's tangential motion"},
  };
  return table;
}

const ErrorCode* find_error_code(std::string_view code) {
  for (const auto& e : error_codes())
    if (e.code == code) return &e;
  return nullptr;
}

int http_status_of(std::string_view code) {
  const ErrorCode* e = find_error_code(code);
  if (!e || e->http_status == 0)
    throw std::logic_error("error code '" + std::string(code) + "' is not a declared refusal (common/wire/error_codes.cpp)");
  return e->http_status;
}

const char* to_string(ErrorSource s) {
  switch (s) {
    case ErrorSource::request: return "request";
    case ErrorSource::spec: return "spec";
    case ErrorSource::server: return "server";
    case ErrorSource::job: return "job";
    case ErrorSource::warning: return "warning";
  }
  return "?";
}

}  // namespace ghostflow::wire
