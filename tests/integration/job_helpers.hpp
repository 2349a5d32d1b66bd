#pragma once
// Small jobs and the few steps every integration test takes with them: submit, poll the status,
// read timestamps. The jobs are schema/examples/quick.json made smaller still (mesh n 8, grid 16):
// about 0.25 ms a step on one core, so that a test controls a job's length with time.end alone.
#include "daemon_process.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

namespace ghostflow::test {

// quick.json with mesh n = 8, time.end = `end` (dt 0.002, samples every 0.01).
nlohmann::json tiny_job(double end, const std::string& name = "tiny");
// Samples such a job records: t = 0, every, 2 every, ..., end.
long expected_samples(double end, double every = 0.01);

// POST /v1/jobs; checks the 201 and returns the id.
std::string submit(const Daemon& d, const nlohmann::json& job, const std::string& query = "");
// submit(), then requires the job to succeed within `timeout`.
std::string submit_and_finish(const Daemon& d, const nlohmann::json& job, std::chrono::milliseconds timeout);
nlohmann::json job_status(const Daemon& d, const std::string& id);
// Polls GET /v1/jobs/{id} until its status is `status` (true) or the timeout passes (false).
bool wait_for_status(const Daemon& d, const std::string& id, const std::string& status,
                     std::chrono::milliseconds timeout);
// Until the job is running and has stored at least `samples` samples.
bool wait_until_running(const Daemon& d, const std::string& id, long samples, std::chrono::milliseconds timeout);
long stored_samples(const Daemon& d, const std::string& id);
// Polls the job until it reports a checkpoint at or past `step` (true), it stops running, or the
// timeout passes.
bool wait_for_checkpoint(const Daemon& d, const std::string& id, long step, std::chrono::milliseconds timeout);

// "2025-03-01T12:00:00.123456Z" -> Unix seconds.
double parse_iso8601(const std::string& s);

// `ghostflowd token create`, as an operator runs it beside the daemon: returns the token.
std::string create_token(const std::filesystem::path& data, const std::string& user, bool admin = false);
// `ghostflowd token revoke --user NAME`; its exit status.
int revoke_user(const std::filesystem::path& data, const std::string& user);

// One user's view of the daemon: every request with their token.
struct Client {
  const Daemon& d;
  std::string token;
  RequestHeaders headers() const { return {{"Authorization", "Bearer " + token}}; }
  HttpResponse get(const std::string& t) const { return http_request(d.port(), "GET", t, "", 10.0, headers()); }
  HttpResponse post(const std::string& t, const std::string& body = "") const {
    return http_request(d.port(), "POST", t, body, 10.0, headers());
  }
  HttpResponse del(const std::string& t) const { return http_request(d.port(), "DELETE", t, "", 10.0, headers()); }
  // POST /v1/jobs; checks the 201 and returns the id.
  std::string submit(const nlohmann::json& job, const std::string& query = "") const;
};

}  // namespace ghostflow::test
